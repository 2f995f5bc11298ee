add_executable(render_test render_test.cpp image_test.cpp palette_test.cpp)
target_link_libraries(render_test PRIVATE fae::render fae::testing PNG::PNG ${STB_LIBRARY} GTest::gtest_main)
# The tests also check internals (the font's glyphs) and write test files with libpng / stb.
target_include_directories(render_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/.. ${STB_INCLUDE_DIR})
gtest_discover_tests(render_test DISCOVERY_TIMEOUT 60)
