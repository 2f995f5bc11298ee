fae_add_plugin(KIND rbf_kernel ID linear SOURCES linear.cpp TESTS linear_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
