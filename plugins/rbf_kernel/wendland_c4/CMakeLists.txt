fae_add_plugin(KIND rbf_kernel ID wendland_c4 SOURCES wendland_c4.cpp TESTS wendland_c4_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
