fae_add_plugin(KIND movement ID translate_axis SOURCES translate_axis.cpp TESTS translate_axis_test.cpp TEST_LIBS fae_movement_testing)
