fae_add_plugin(KIND rbf_kernel ID cubic SOURCES cubic.cpp TESTS cubic_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
