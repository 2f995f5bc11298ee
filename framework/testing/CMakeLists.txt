# Helpers every test may use: the corpus location, the project's data copies of the standard's
# facts, temporary files, running a command. Links only GoogleTest and the standard library;
# grid.hpp, the tests' flat mesh, is header-only and needs the mesh library's headers (every test
# that includes it links fae_mesh).
add_library(fae_testing STATIC testing.cpp)
add_library(fae::testing ALIAS fae_testing)
target_include_directories(fae_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fae_testing PUBLIC GTest::gtest)
target_compile_definitions(fae_testing PRIVATE
  FAE_CORPUS_DIR_DEFAULT="${FAE_CORPUS_DIR}"
  FAE_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/framework/core/tests/data")
