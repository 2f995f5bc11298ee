fae_add_plugin(KIND movement ID rotate_rigid SOURCES rotate_rigid.cpp TESTS rotate_rigid_test.cpp TEST_LIBS fae_movement_testing)
