// wu_c0: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_wu_c0();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_wu_c0()); }

TEST(WuC0, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"wu", true, -1, true, 1, 0});
}

TEST(WuC0, ValuesMatchTheFormula) {
  rbf_testing::expect_values(
      *kernel(),
      {{0.0, 16.0}, {0.25, 7.77667236328125}, {0.5, 2.2578125}, {0.75, 0.19964599609375}, {0.9, 0.0061945}});
}

TEST(WuC0, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(WuC0, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

TEST(WuC0, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.25, 0.6, 1.5});
}

// Bochner: phi(|x|) is strictly positive definite on R^3 iff its 3D Fourier transform is
// non-negative and not zero; sampled on (0, 200].
TEST(WuC0, FourierTransformIsPositive) {
  auto k = kernel();
  for (double w = 0.25; w <= 200; w += 0.25)
    EXPECT_GT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
}

}  // namespace
}  // namespace fae
