// wu_c4: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_wu_c4();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_wu_c4()); }

TEST(WuC4, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"wu", true, -1, true, 1, 4});
}

TEST(WuC4, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 6.0},
                                         {0.25, 3.80376935005188},
                                         {0.5, 0.86767578125},
                                         {0.75, 0.029340505599975586},
                                         {0.9, 0.00017994345}});
}

TEST(WuC4, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(WuC4, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

TEST(WuC4, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.25, 0.6, 1.5});
}

// Bochner: phi(|x|) is strictly positive definite on R^3 iff its 3D Fourier transform is
// non-negative and not zero; sampled on (0, 60].
TEST(WuC4, FourierTransformIsPositive) {
  auto k = kernel();
  for (double w = 0.25; w <= 60; w += 0.25)
    EXPECT_GT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
}

}  // namespace
}  // namespace fae
