// multiquadric: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_multiquadric();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_multiquadric()); }

TEST(Multiquadric, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"multiquadric", false, 0, false, -1, -1});
}

TEST(Multiquadric, ValuesMatchTheFormula) {
  rbf_testing::expect_values(
      *kernel(), {{0.0, 1.0}, {0.5, 1.118033988749895}, {1.0, 1.4142135623730951}, {2.0, 2.23606797749979}});
}

TEST(Multiquadric, DeclaredSmoothnessIsTheMeasuredOne) {
  rbf_testing::expect_declared_smoothness(*kernel(), 3, 0.25);
}

TEST(Multiquadric, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.05, 0.2, 0.5});
}

}  // namespace
}  // namespace fae
