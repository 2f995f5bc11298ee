fae_add_plugin(KIND rbf_kernel ID wendland_c2 SOURCES wendland_c2.cpp TESTS wendland_c2_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
