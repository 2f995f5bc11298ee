fae_add_plugin(KIND fit ID symmetry SOURCES symmetry.cpp TESTS symmetry_test.cpp)
