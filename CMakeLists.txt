cmake_minimum_required(VERSION 3.25)
project(fae VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# builtin: every plugin is linked into the host (the default).
# module:  every plugin is a MODULE in ${CMAKE_BINARY_DIR}/plugins that the host dlopen()s.
set(FAE_PLUGIN_MODE builtin CACHE STRING "How plugins reach the host: builtin or module")
set_property(CACHE FAE_PLUGIN_MODE PROPERTY STRINGS builtin module)
option(FAE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FAE_BUILD_TESTS "Build the tests" ON)
option(FAE_WERROR "Treat compiler warnings as errors (CI)" OFF)
option(FAE_BUILD_BENCH "Build the benchmarks (needs Google Benchmark)" OFF)
option(FAE_BUILD_FUZZ "Build the libFuzzer targets (clang; docs/fuzzing.md)" OFF)
set(FAE_CORPUS_DIR "${CMAKE_SOURCE_DIR}/../shared/corpus" CACHE PATH
    "Third-party test corpus (read by tests, never copied into the project)")

add_compile_options(-Wall -Wextra -Wpedantic)
if(FAE_WERROR)
  add_compile_options(-Werror)
endif()
if(FAE_BUILD_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "FAE_BUILD_FUZZ needs clang (CC=clang-14 CXX=clang++-14): libFuzzer is clang's")
  endif()
  # Everything instrumented for coverage; the fuzz targets alone link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  add_custom_target(fuzz_all)  # every fuzz_<name> (fae_add_fuzz_target)
endif()
if(FAE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> and <functional> when the
  # sanitizers instrument them (false positives: the same code is clean without -fsanitize).
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(pugixml REQUIRED)
find_package(CLI11 REQUIRED)

set(FAE_PLUGIN_OUTPUT_DIR "${CMAKE_BINARY_DIR}/plugins")
include(cmake/FaeStage.cmake)
include(cmake/FaePlugin.cmake)

if(FAE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

add_subdirectory(framework)
get_property(stage_graph GLOBAL PROPERTY FAE_STAGE_GRAPH)
file(WRITE ${CMAKE_BINARY_DIR}/generated/stage_graph.txt "${stage_graph}")  # for layout_test
add_subdirectory(plugins)
fae_generate_builtins()
add_subdirectory(web)
add_subdirectory(framework/cli)
if(FAE_BUILD_TESTS)
  add_subdirectory(conformance)
endif()

if(FAE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
