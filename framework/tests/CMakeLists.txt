# Modules for the loader tests, each in its own directory.
set(test_plugins ${CMAKE_BINARY_DIR}/test_plugins)
set(src ${CMAKE_CURRENT_SOURCE_DIR}/plugins/test_plugin.cpp)
fae_add_plugin_module(test_good test_good SOURCES ${src}
  DEFINITIONS FAE_TEST_PLUGIN_ID=test_good OUTPUT_DIR ${test_plugins}/good)
fae_add_plugin_module(test_wrong_abi test_wrong_abi SOURCES ${src}
  DEFINITIONS FAE_TEST_PLUGIN_ID=test_wrong_abi "FAE_TEST_ABI=(FAE_PLUGIN_ABI + 41)"
  OUTPUT_DIR ${test_plugins}/wrong_abi)
fae_add_plugin_module(test_no_entry test_no_entry SOURCES ${src}
  DEFINITIONS FAE_TEST_PLUGIN_ID=test_no_entry FAE_TEST_NO_ENTRY OUTPUT_DIR ${test_plugins}/no_entry)
fae_add_plugin_module(test_dup_a test_dup SOURCES ${src}
  DEFINITIONS FAE_TEST_PLUGIN_ID=test_dup OUTPUT_DIR ${test_plugins}/dup_a)
fae_add_plugin_module(test_dup_b test_dup SOURCES ${src}
  DEFINITIONS FAE_TEST_PLUGIN_ID=test_dup OUTPUT_DIR ${test_plugins}/dup_b)
fae_add_plugin_module(fap_text_copy fap_text
  SOURCES ${CMAKE_SOURCE_DIR}/plugins/fap_source/fap_text/fap_text.cpp OUTPUT_DIR ${test_plugins}/fap_text)
set(test_modules fae_plugin_test_good_module fae_plugin_test_wrong_abi_module
  fae_plugin_test_no_entry_module fae_plugin_test_dup_a_module fae_plugin_test_dup_b_module
  fae_plugin_fap_text_copy_module)

add_executable(framework_test
  fap_table_test.cpp
  fapu_test.cpp
  rbf_interpolation_test.cpp
  registry_test.cpp
)
target_link_libraries(framework_test PRIVATE fae::framework fae::builtins fae::testing GTest::gtest_main)
target_compile_definitions(framework_test PRIVATE FAE_TEST_PLUGIN_DIR="${test_plugins}")
add_dependencies(framework_test ${test_modules})
gtest_discover_tests(framework_test DISCOVERY_TIMEOUT 60)
if(FAE_PLUGIN_MODE STREQUAL "module")
  # No built-ins in a module build: the RBF tests load the kernels from the build's plugin
  # directory (plugins/CMakeLists.txt makes framework_test depend on those modules).
  target_compile_definitions(framework_test PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()

# Mesh reading, writing and checking.
add_executable(mesh_test
  mesh_check_test.cpp
  mesh_obj_test.cpp
  mesh_robustness_test.cpp
  mesh_vrml_test.cpp
  mesh_write_test.cpp
)
target_link_libraries(mesh_test PRIVATE fae::framework fae::testing GTest::gtest_main)
gtest_discover_tests(mesh_test DISCOVERY_TIMEOUT 60)

# The animator, sound ranges and lip contact on the built-in head.
add_executable(animation_test animation_test.cpp)
target_link_libraries(animation_test PRIVATE fae::framework fae::builtins fae::testing GTest::gtest_main)
gtest_discover_tests(animation_test DISCOVERY_TIMEOUT 60)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(animation_test PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()

# The built-in head, its semantics, model files and checks.
add_executable(model_test head_test.cpp model_io_test.cpp)
target_link_libraries(model_test PRIVATE fae::framework fae::testing GTest::gtest_main)
gtest_discover_tests(model_test DISCOVERY_TIMEOUT 120)
# A head from another generator (quad_head.cpp) through `fae semantics` and `fae model check`.
add_executable(third_party_model_test third_party_model_test.cpp)
target_link_libraries(third_party_model_test PRIVATE fae::framework fae::testing GTest::gtest_main)
target_compile_definitions(third_party_model_test PRIVATE FAE_EXE="$<TARGET_FILE:fae>")
add_dependencies(third_party_model_test fae)
gtest_discover_tests(third_party_model_test DISCOVERY_TIMEOUT 60)

# The calibration block: FDP files, the calibrator, the texture warp, the built-in targets.
add_executable(calibration_test calibration_test.cpp)
target_link_libraries(calibration_test PRIVATE fae::framework fae::builtins fae::testing GTest::gtest_main)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(calibration_test PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()
gtest_discover_tests(calibration_test DISCOVERY_TIMEOUT 60)
