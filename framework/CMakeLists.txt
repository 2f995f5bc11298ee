# FAE's data files, built into the library (no path to find at run time).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/visemes.yaml FAE_VISEMES_YAML)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/data/expressions.yaml FAE_EXPRESSIONS_YAML)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/builtin_tables.cpp.in ${CMAKE_BINARY_DIR}/generated/builtin_tables.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS data/visemes.yaml data/expressions.yaml)
# The conformance profiles and manifests, likewise.
foreach(p simple calibration)
  string(TOUPPER ${p} P)
  set(FAE_${P}_PROFILE "")
  set(FAE_${P}_MANIFEST "")
  if(EXISTS ${CMAKE_SOURCE_DIR}/profiles/${p}.yaml)
    file(READ ${CMAKE_SOURCE_DIR}/profiles/${p}.yaml FAE_${P}_PROFILE)
    file(READ ${CMAKE_SOURCE_DIR}/conformance/${p}/manifest.yaml FAE_${P}_MANIFEST)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 ${CMAKE_SOURCE_DIR}/profiles/${p}.yaml ${CMAKE_SOURCE_DIR}/conformance/${p}/manifest.yaml)
  endif()
endforeach()
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/src/conformance/shipped_profiles.cpp.in
               ${CMAKE_BINARY_DIR}/generated/shipped_profiles.cpp @ONLY)

add_library(fae_framework SHARED
  src/animator.cpp
  src/builtin_sequence.cpp
  src/calibration.cpp
  src/calibration_field.cpp
  src/calibration_targets.cpp
  src/conformance/conformance.cpp
  src/conformance/calibration_checks.cpp
  src/conformance/simple_checks.cpp
  ${CMAKE_BINARY_DIR}/generated/shipped_profiles.cpp
  src/error.cpp
  src/face_model.cpp
  src/fdp.cpp
  src/fap_rules.cpp
  src/fap_decoder.cpp
  src/fap_source.cpp
  src/fap_stats.cpp
  src/fap_stream.cpp
  src/fap_table.cpp
  src/fapu.cpp
  src/feature_point.cpp
  src/geodesic.cpp
  src/head/head_builder.cpp
  src/high_level_tables.cpp
  ${CMAKE_BINARY_DIR}/generated/builtin_tables.cpp
  src/head/head_options.cpp
  src/head/head_parts.cpp
  src/head/head_semantics.cpp
  src/head/head_shape.cpp
  src/head/head_skin.cpp
  src/head/head_surface.cpp
  src/line_reader.cpp
  src/mesh.cpp
  src/mesh_check.cpp
  src/mesh_components.cpp
  src/mesh_edges.cpp
  src/mesh_geometry.cpp
  src/mesh_io.cpp
  src/mesh_io_obj.cpp
  src/mesh_io_ply.cpp
  src/mesh_io_text.cpp
  src/mesh_io_vrml.cpp
  src/mesh_topology.cpp
  src/model_check.cpp
  src/model_io.cpp
  src/model_source.cpp
  src/plugin.cpp
  src/point_grid.cpp
  src/polygon_triangulation.cpp
  src/rbf_interpolation.cpp
  src/quad_head.cpp
  src/registry.cpp
  src/rule.cpp
  src/joint_limit.cpp
  src/lid_contact.cpp
  src/lip_contact.cpp
  src/rule_generation.cpp
  src/sound_range.cpp
  src/semantics.cpp
  src/texture_calibration.cpp
  src/untangle.cpp
  src/weight_families.cpp
)
add_library(fae::framework ALIAS fae_framework)
target_include_directories(fae_framework PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(fae_framework PUBLIC Eigen3::Eigen fmt::fmt PRIVATE yaml-cpp ${CMAKE_DL_LIBS})
set_target_properties(fae_framework PROPERTIES OUTPUT_NAME fae LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

if(FAE_BUILD_TESTS)
  # Helpers every test may use: the corpus location, temporary files.
  add_library(fae_testing STATIC tests/testing.cpp)
  add_library(fae::testing ALIAS fae_testing)
  target_include_directories(fae_testing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  target_link_libraries(fae_testing PUBLIC fae::framework GTest::gtest)
  target_compile_definitions(fae_testing PRIVATE
    FAE_CORPUS_DIR_DEFAULT="${FAE_CORPUS_DIR}"
    FAE_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/tests/data")
  add_subdirectory(tests)
endif()
