# model: the face model (mesh + semantics), semantics and their derivation from feature points,
# model files and checks, the built-in head and the quad head generators, model sources.
fae_add_stage(model DEPENDS core mesh
  SOURCES
    src/face_model.cpp
    src/fap_rules.cpp
    src/head/head_builder.cpp
    src/head/head_options.cpp
    src/head/head_parts.cpp
    src/head/head_semantics.cpp
    src/head/head_shape.cpp
    src/head/head_skin.cpp
    src/head/head_surface.cpp
    src/model_check.cpp
    src/model_io.cpp
    src/model_source.cpp
    src/quad_head.cpp
    src/semantics.cpp
    src/xface_fdp.cpp
  PRIVATE_LIBS yaml-cpp pugixml::pugixml)

if(FAE_BUILD_TESTS)
  fae_add_test(model_test SOURCES tests/head_test.cpp tests/model_io_test.cpp LIBS fae::model)
  # A head from another generator (quad_head.cpp) through `fae semantics` and `fae model check`.
  fae_add_test(third_party_model_test SOURCES tests/third_party_model_test.cpp LIBS fae::model
    DEFINITIONS FAE_EXE="$<TARGET_FILE:fae>")
  add_dependencies(third_party_model_test fae)
endif()
fae_add_fuzz_target(semantics SOURCES tests/fuzz_semantics.cpp LIBS fae::model)
fae_add_fuzz_target(feature_points SOURCES tests/fuzz_feature_points.cpp LIBS fae::model)
fae_add_fuzz_target(xface_fdp SOURCES tests/fuzz_xface_fdp.cpp LIBS fae::model)
