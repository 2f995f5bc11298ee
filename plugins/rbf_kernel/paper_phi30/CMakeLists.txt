fae_add_plugin(KIND rbf_kernel ID paper_phi30 SOURCES paper_phi30.cpp TESTS paper_phi30_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
