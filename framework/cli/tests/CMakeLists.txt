add_executable(cli_test cli_test.cpp)
target_link_libraries(cli_test PRIVATE fae::framework fae::builtins fae::testing GTest::gtest_main)
target_compile_definitions(cli_test PRIVATE FAE_EXE="$<TARGET_FILE:fae>"
  FAE_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
add_dependencies(cli_test fae)
gtest_discover_tests(cli_test DISCOVERY_TIMEOUT 60)

add_executable(calibration_cli_test calibration_cli_test.cpp)
target_link_libraries(calibration_cli_test PRIVATE fae::framework fae::testing GTest::gtest_main)
target_compile_definitions(calibration_cli_test PRIVATE FAE_EXE="$<TARGET_FILE:fae>")
add_dependencies(calibration_cli_test fae)
gtest_discover_tests(calibration_cli_test DISCOVERY_TIMEOUT 60)
