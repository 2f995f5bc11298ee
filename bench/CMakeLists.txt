# Google Benchmark programs (-DFAE_BUILD_BENCH=ON); figures go in docs/ with the machine and the
# command that produced them.
find_package(benchmark REQUIRED)

add_executable(weighting_bench weighting_bench.cpp)
target_link_libraries(weighting_bench PRIVATE fae::framework fae_plugin_fae_bounds fae_plugin_raised_cosine
                      fae_plugin_geodesic benchmark::benchmark)
