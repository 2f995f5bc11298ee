fae_add_plugin(KIND weighting ID biharmonic SOURCES biharmonic.cpp TESTS biharmonic_test.cpp)
