# The conformance suites as tests (the manifests are in conformance/<profile>/, the profiles in
# profiles/; both are built into the library for `fae conformance`).
add_executable(conformance_test conformance_test.cpp)
target_link_libraries(conformance_test PRIVATE fae::framework fae::builtins fae::testing GTest::gtest_main)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(conformance_test PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()
gtest_discover_tests(conformance_test DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
