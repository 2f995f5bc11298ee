# rig: a model's rules as a glTF 2.0 rig — morph targets for the local movements, a skeleton for
# the rigid parts and the head (docs/rig.md).
fae_add_stage(rig DEPENDS core mesh stream model rules animation render sinks
  SOURCES
    src/rig.cpp
    src/rig_contact.cpp
    src/rig_gltf.cpp)

if(FAE_BUILD_TESTS)
  fae_add_test(rig_test LIBS fae::rig fae::animation fae::model fae::stream fae_gltf_testing PLUGINS
    SOURCES tests/rig_test.cpp)
endif()

if(FAE_BUILD_TESTS)
  add_test(NAME KhronosValidator.RigAndDecodeOutputsPassClean
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/khronos_validator_test.sh $<TARGET_FILE:fae> ${CMAKE_SOURCE_DIR}
            ${FAE_CORPUS_DIR})
  set_tests_properties(KhronosValidator.RigAndDecodeOutputsPassClean PROPERTIES TIMEOUT 300)
endif()
