# animation: the per-frame animator over a model's rules.
fae_add_stage(animation DEPENDS core mesh rules SOURCES src/animator.cpp src/fold_guard.cpp)

if(FAE_BUILD_TESTS)
  # The animator, sound ranges and lip contact on the built-in head.
  fae_add_test(animation_test SOURCES tests/animation_test.cpp tests/rule_cache_test.cpp LIBS fae::animation fae::model PLUGINS)
endif()
