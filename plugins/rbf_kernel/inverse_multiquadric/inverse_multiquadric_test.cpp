// inverse_multiquadric: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_inverse_multiquadric();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_inverse_multiquadric()); }

TEST(InverseMultiquadric, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"multiquadric", false, -1, true, 1, -1});
}

TEST(InverseMultiquadric, ValuesMatchTheFormula) {
  rbf_testing::expect_values(
      *kernel(),
      {{0.0, 1.0}, {0.5, 0.8944271909999159}, {1.0, 0.7071067811865475}, {2.0, 0.4472135954999579}});
}

TEST(InverseMultiquadric, DeclaredSmoothnessIsTheMeasuredOne) {
  rbf_testing::expect_declared_smoothness(*kernel(), 3, 0.25);
}

TEST(InverseMultiquadric, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.05, 0.2, 0.5});
}

}  // namespace
}  // namespace fae
