fae_add_plugin(KIND movement ID dilate_pupil SOURCES dilate_pupil.cpp TESTS dilate_pupil_test.cpp TEST_LIBS fae_movement_testing)
