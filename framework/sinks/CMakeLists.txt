# sinks: where decoded frames go — OBJ sequences, glTF 2.0 with morph targets, PNG frames with a
# contact sheet and an mp4 (through an ffmpeg child process), a progress bar
# (docs/formats/outputs.md).
find_package(nlohmann_json 3.10 REQUIRED)
fae_add_stage(sinks DEPENDS core mesh render
  SOURCES
    src/gltf_builder.cpp
    src/gltf_sink.cpp
    src/multi_sink.cpp
    src/obj_sequence_sink.cpp
    src/picture_sink.cpp
    src/progress.cpp
    src/sink_common.cpp
    src/video_encoder.cpp
  PUBLIC_LIBS nlohmann_json::nlohmann_json)

if(FAE_BUILD_TESTS)
  # The tests' own glTF reader and checker, for every test that reads a glTF file.
  add_library(fae_gltf_testing STATIC tests/gltf_validator.cpp)
  target_include_directories(fae_gltf_testing PUBLIC tests)
  target_link_libraries(fae_gltf_testing PUBLIC nlohmann_json::nlohmann_json)
  fae_add_test(sinks_test LIBS fae::sinks fae_gltf_testing
    SOURCES
      tests/gltf_sink_test.cpp
      tests/gltf_validator_test.cpp
      tests/multi_sink_test.cpp
      tests/obj_sequence_sink_test.cpp
      tests/picture_sink_test.cpp
      tests/progress_test.cpp)
  target_include_directories(sinks_test PRIVATE src)
endif()
