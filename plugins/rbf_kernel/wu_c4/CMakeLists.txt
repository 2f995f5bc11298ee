fae_add_plugin(KIND rbf_kernel ID wu_c4 SOURCES wu_c4.cpp TESTS wu_c4_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
