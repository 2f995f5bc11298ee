fae_add_plugin(KIND movement ID tongue_roll SOURCES tongue_roll.cpp TESTS tongue_roll_test.cpp TEST_LIBS fae_movement_testing)
