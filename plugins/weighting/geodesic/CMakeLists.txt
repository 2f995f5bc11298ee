fae_add_plugin(KIND weighting ID geodesic SOURCES geodesic.cpp TESTS geodesic_test.cpp TEST_LIBS fae_plugin_raised_cosine fae_plugin_fae_bounds)
