fae_add_plugin(KIND weighting ID raised_cosine SOURCES raised_cosine.cpp TESTS raised_cosine_test.cpp)
