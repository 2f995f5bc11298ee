# The fuzzing tools (docs/fuzzing.md): make_seeds, a program of the ordinary build that writes
# the targets' seed corpora at run time, and run.sh. The targets themselves sit beside the
# parsers they feed (fae_add_fuzz_target) and build only with -DFAE_BUILD_FUZZ=ON.
if(FAE_BUILD_FUZZ OR NOT FAE_BUILD_TESTS)
  return()
endif()
add_executable(make_seeds EXCLUDE_FROM_ALL make_seeds.cpp)
target_link_libraries(make_seeds PRIVATE fae::calibration fae::rules fae::model fae::mesh fae::stream fae_plugin_fba
                      fae_plugin_fap_text)
set_target_properties(make_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
