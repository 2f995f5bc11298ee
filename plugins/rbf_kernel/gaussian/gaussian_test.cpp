// gaussian: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_gaussian();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_gaussian()); }

TEST(Gaussian, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"gaussian", false, -1, true, 1, -1});
}

TEST(Gaussian, ValuesMatchTheFormula) {
  rbf_testing::expect_values(
      *kernel(),
      {{0.0, 1.0}, {0.5, 0.7788007830714049}, {1.0, 0.36787944117144233}, {2.0, 0.01831563888873418}});
}

TEST(Gaussian, DeclaredSmoothnessIsTheMeasuredOne) {
  rbf_testing::expect_declared_smoothness(*kernel(), 3, 0.25);
}

TEST(Gaussian, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.05, 0.1, 0.2});
}

}  // namespace
}  // namespace fae
