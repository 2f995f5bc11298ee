fae_add_plugin(KIND rbf_kernel ID thin_plate SOURCES thin_plate.cpp TESTS thin_plate_test.cpp
  TEST_LIBS fae_rbf_kernel_testing)
