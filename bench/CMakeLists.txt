# Google Benchmark programs (-DFAE_BUILD_BENCH=ON); figures go in docs/benchmarks.md with the
# machine and the command that produced them.
find_package(benchmark REQUIRED)

# fae_add_bench(<name> LIBS <targets...> [PLUGINS]): <name>.cpp linked with LIBS; PLUGINS: with
# the plugins, linked in or (module mode) loaded from the build's plugin directory.
function(fae_add_bench name)
  cmake_parse_arguments(B "PLUGINS" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${B_LIBS} benchmark::benchmark)
  if(B_PLUGINS)
    fae_use_build_plugins(${name})
  endif()
endfunction()

fae_add_bench(rbf_bench LIBS fae::calibration PLUGINS)
fae_add_bench(weighting_bench LIBS fae::model fae_plugin_fae_bounds fae_plugin_raised_cosine fae_plugin_geodesic fae_plugin_biharmonic)
fae_add_bench(sinks_bench LIBS fae::sinks fae::model)
fae_add_bench(animation_bench LIBS fae::animation PLUGINS)
fae_add_bench(calibration_bench LIBS fae::calibration PLUGINS)
fae_add_bench(foreign_head_bench LIBS fae::calibration PLUGINS)
fae_add_bench(fba_bench LIBS fae::stream fae_plugin_fba fae_plugin_fap_text)
target_compile_definitions(fba_bench PRIVATE FAE_CORPUS_DIR_DEFAULT="${FAE_CORPUS_DIR}")
