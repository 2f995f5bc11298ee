fae_add_plugin(KIND rbf_kernel ID wu_c0 SOURCES wu_c0.cpp TESTS wu_c0_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
