# rules: rules as data, their generation from a model's semantics by the movement and weighting
# plugins (whose interfaces are here), weight families, reach, the fold certificate, lip and lid
# contact, and the soundness measure of posed meshes.
fae_add_stage(rules DEPENDS core mesh model
  SOURCES
    src/eyeball_contact.cpp
    src/fold_certificate.cpp
    src/joint_limit.cpp
    src/lid_contact.cpp
    src/lip_contact.cpp
    src/reach.cpp
    src/rule.cpp
    src/rule_cache.cpp
    src/rule_generation.cpp
    src/sound_mesh.cpp
    src/weight_families.cpp)

# The interfaces of the plugin kinds whose header is here (cmake/FaePlugin.cmake).
foreach(kind movement weighting)
  add_library(fae_${kind}_interface INTERFACE)
  add_library(fae::${kind}_interface ALIAS fae_${kind}_interface)
  target_link_libraries(fae_${kind}_interface INTERFACE fae::rules)
endforeach()

fae_add_fuzz_target(rule_cache SOURCES tests/fuzz_rule_cache.cpp LIBS fae::rules)

if(FAE_BUILD_TESTS)
  fae_add_test(rules_test SOURCES tests/fold_certificate_test.cpp tests/reach_test.cpp LIBS fae::rules)
endif()
