fae_add_plugin(KIND weighting ID fae_bounds SOURCES fae_bounds.cpp TESTS fae_bounds_test.cpp)
