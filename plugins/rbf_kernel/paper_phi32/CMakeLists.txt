fae_add_plugin(KIND rbf_kernel ID paper_phi32 SOURCES paper_phi32.cpp TESTS paper_phi32_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
