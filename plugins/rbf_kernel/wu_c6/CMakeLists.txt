fae_add_plugin(KIND rbf_kernel ID wu_c6 SOURCES wu_c6.cpp TESTS wu_c6_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
