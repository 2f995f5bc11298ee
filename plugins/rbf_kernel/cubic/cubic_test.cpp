// cubic: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_cubic();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_cubic()); }

TEST(Cubic, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"polyharmonic", false, 1, false, 1, 2});
}

TEST(Cubic, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 0.0}, {0.5, 0.125}, {1.0, 1.0}, {2.0, 8.0}});
}

TEST(Cubic, DeclaredSmoothnessIsTheMeasuredOne) {
  rbf_testing::expect_declared_smoothness(*kernel(), 3, 0.25);
}

TEST(Cubic, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.5, 1.0, 4.0});
}

// The third derivative at 0+ is 6: phi(|x|) = |x|^3 is C^2, not C^3.
TEST(Cubic, ThirdDerivativeAtTheOriginIsSix) {
  const auto d = rbf_testing::one_sided_derivatives(*kernel(), 0, 1, 3);
  EXPECT_NEAR(d.at_start[3], 6, 1e-6);
}

}  // namespace
}  // namespace fae
