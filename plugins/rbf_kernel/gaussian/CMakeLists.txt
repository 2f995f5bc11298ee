fae_add_plugin(KIND rbf_kernel ID gaussian SOURCES gaussian.cpp TESTS gaussian_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
