fae_add_plugin(KIND rbf_kernel ID wu_c2 SOURCES wu_c2.cpp TESTS wu_c2_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
