# cli: the `fae` command. Uses every stage and links every plugin.
add_executable(fae
  src/main.cpp
  src/host.cpp
  src/cmd_plugins.cpp
  src/cmd_inspect.cpp
  src/cmd_convert.cpp
  src/cmd_decode.cpp
  src/cmd_rig.cpp
  src/cmd_view.cpp
  src/http_server.cpp
  src/cmd_model.cpp
  src/cmd_render.cpp
  src/cmd_conformance.cpp
  src/cmd_fdp.cpp
  src/cmd_fit.cpp
  src/cmd_fit_derive.cpp
  src/fit_chain.cpp
  src/model_rules.cpp)
target_link_libraries(fae PRIVATE fae::core fae::mesh fae::stream fae::model fae::rules fae::animation
                      fae::calibration fae::render fae::sinks fae::rig fae::conformance fae::builtins CLI11::CLI11 yaml-cpp)
set_target_properties(fae PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_compile_definitions(fae PRIVATE FAE_CORPUS_DIR_DEFAULT="${FAE_CORPUS_DIR}" FAE_VIEWER_DIR="${FAE_VIEWER_DIR}")
if(TARGET fae_viewer)
  add_dependencies(fae fae_viewer)
endif()
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(fae PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
  add_dependencies(fae fae_plugin_modules)
endif()

if(FAE_BUILD_TESTS)
  fae_add_test(cli_test SOURCES tests/cli_test.cpp tests/convert_cli_test.cpp LIBS fae::stream PLUGINS
    DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>" FAE_TEST_PLUGIN_DIR="${CMAKE_BINARY_DIR}/test_plugins")
  add_dependencies(cli_test fae fae_test_plugin_modules)
  fae_add_test(calibration_cli_test SOURCES tests/calibration_cli_test.cpp LIBS fae::calibration
    DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>")
  add_dependencies(calibration_cli_test fae)
  fae_add_test(fit_cli_test SOURCES tests/fit_cli_test.cpp LIBS fae::stream PLUGINS
    DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>" FAE_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  add_dependencies(fit_cli_test fae)
  # Heads like third-party ones: placeholders, far and missing feature points, other units, no
  # eyeballs; Xface .fdp files (issue 13).
  fae_add_test(foreign_head_test SOURCES tests/foreign_head_test.cpp LIBS fae::model
    DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>")
  add_dependencies(foreign_head_test fae)
  # fae rig and fae view (issue 16); the viewer in headless Chromium and the Khronos validator
  # run from shell scripts (they need node, web/node_modules and chromium: .ci/install-deps).
  fae_add_test(view_cli_test SOURCES tests/view_cli_test.cpp DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>")
  add_dependencies(view_cli_test fae)
  add_test(NAME ViewerBrowser.PlaysSyncedMatchesFaesPictureAndPoses
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/viewer_browser_test.sh $<TARGET_FILE:fae> ${CMAKE_SOURCE_DIR}
            ${FAE_CORPUS_DIR})
  set_tests_properties(ViewerBrowser.PlaysSyncedMatchesFaesPictureAndPoses PROPERTIES TIMEOUT 300)
endif()
