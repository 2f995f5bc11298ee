fae_add_plugin(KIND movement ID jaw SOURCES jaw.cpp TESTS jaw_test.cpp TEST_LIBS fae_movement_testing)
