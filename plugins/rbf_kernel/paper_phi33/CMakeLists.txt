fae_add_plugin(KIND rbf_kernel ID paper_phi33 SOURCES paper_phi33.cpp TESTS paper_phi33_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
