fae_add_plugin(KIND rbf_kernel ID multiquadric SOURCES multiquadric.cpp TESTS multiquadric_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
