// linear: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_linear();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_linear()); }

TEST(Linear, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"polyharmonic", false, 0, false, -1, 0});
}

TEST(Linear, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 0.0}, {0.5, 0.5}, {1.0, 1.0}, {2.0, 2.0}});
}

TEST(Linear, DeclaredSmoothnessIsTheMeasuredOne) {
  rbf_testing::expect_declared_smoothness(*kernel(), 3, 0.25);
}

TEST(Linear, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.5, 1.0, 4.0});
}

// The first derivative at 0+ is 1: |x| is a cone, C^0.
TEST(Linear, FirstDerivativeAtTheOriginIsOne) {
  const auto d = rbf_testing::one_sided_derivatives(*kernel(), 0, 1, 1);
  EXPECT_NEAR(d.at_start[1], 1, 1e-9);
}

}  // namespace
}  // namespace fae
