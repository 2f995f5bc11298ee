find_package(nlohmann_json 3.10 REQUIRED)
add_executable(sinks_test
  gltf_sink_test.cpp
  gltf_validator.cpp
  gltf_validator_test.cpp
  multi_sink_test.cpp
  obj_sequence_sink_test.cpp
  picture_sink_test.cpp
  progress_test.cpp
)
target_link_libraries(sinks_test PRIVATE fae::sinks fae::testing nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(sinks_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
gtest_discover_tests(sinks_test DISCOVERY_TIMEOUT 60)
