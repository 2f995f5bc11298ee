# fae_sinks: where decoded frames go — OBJ sequences, glTF 2.0 with morph targets, PNG frames with
# a contact sheet and an mp4 (through an ffmpeg child process), a progress bar
# (docs/formats/outputs.md). Links fae::render for the pictures.
add_library(fae_sinks SHARED
  gltf_sink.cpp
  multi_sink.cpp
  obj_sequence_sink.cpp
  picture_sink.cpp
  progress.cpp
  sink_common.cpp
  video_encoder.cpp
)
add_library(fae::sinks ALIAS fae_sinks)
target_link_libraries(fae_sinks PUBLIC fae::framework fae::render PRIVATE fmt::fmt)
target_include_directories(fae_sinks PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(fae_sinks PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(FAE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
