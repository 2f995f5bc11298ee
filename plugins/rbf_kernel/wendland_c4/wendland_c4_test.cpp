// wendland_c4: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_wendland_c4();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_wendland_c4()); }

TEST(WendlandC4, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"wendland", true, -1, true, 1, 4});
}

TEST(WendlandC4, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 1.0},
                                         {0.25, 0.5747222900390625},
                                         {0.5, 0.10807291666666667},
                                         {0.75, 0.0029449462890625},
                                         {0.9, 1.585e-05}});
}

TEST(WendlandC4, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(WendlandC4, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

TEST(WendlandC4, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.25, 0.6, 1.5});
}

// Bochner: phi(|x|) is strictly positive definite on R^3 iff its 3D Fourier transform is
// non-negative and not zero; sampled on (0, 60].
TEST(WendlandC4, FourierTransformIsPositive) {
  auto k = kernel();
  for (double w = 0.25; w <= 60; w += 0.25)
    EXPECT_GT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
}

}  // namespace
}  // namespace fae
