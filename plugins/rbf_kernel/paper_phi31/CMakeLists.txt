fae_add_plugin(KIND rbf_kernel ID paper_phi31 SOURCES paper_phi31.cpp TESTS paper_phi31_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
