# Google Benchmark programs (-DFAE_BUILD_BENCH=ON); figures go in docs/benchmarks.md with the
# machine and the command that produced them.
find_package(benchmark REQUIRED)

add_executable(rbf_bench rbf_bench.cpp)
target_link_libraries(rbf_bench PRIVATE fae::framework fae::builtins benchmark::benchmark)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(rbf_bench PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()

add_executable(weighting_bench weighting_bench.cpp)
target_link_libraries(weighting_bench PRIVATE fae::framework fae_plugin_fae_bounds fae_plugin_raised_cosine
                      fae_plugin_geodesic benchmark::benchmark)

add_executable(sinks_bench sinks_bench.cpp)
target_link_libraries(sinks_bench PRIVATE fae::sinks benchmark::benchmark)

add_executable(animation_bench animation_bench.cpp)
target_link_libraries(animation_bench PRIVATE fae::framework fae::builtins benchmark::benchmark)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(animation_bench PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()

add_executable(calibration_bench calibration_bench.cpp)
target_link_libraries(calibration_bench PRIVATE fae::framework fae::builtins benchmark::benchmark)
if(FAE_PLUGIN_MODE STREQUAL "module")
  target_compile_definitions(calibration_bench PRIVATE FAE_DEFAULT_PLUGIN_DIR="${FAE_PLUGIN_OUTPUT_DIR}")
endif()
