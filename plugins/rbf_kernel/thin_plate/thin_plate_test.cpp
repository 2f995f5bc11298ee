// thin_plate: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_thin_plate();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_thin_plate()); }

TEST(ThinPlate, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"polyharmonic", false, 1, false, 1, 1});
}

TEST(ThinPlate, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(),
                             {{0.0, 0.0}, {0.5, -0.17328679513998632}, {1.0, 0.0}, {2.0, 2.772588722239781}});
}

TEST(ThinPlate, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.5, 1.0, 4.0});
}

// C^1 on R^3: phi'(0+) = lim h log h = 0, but phi''(r) = 2 log r + 3 is unbounded at 0.
TEST(ThinPlate, FirstDerivativeVanishesSecondDiverges) {
  auto k = kernel();
  double previous = 0;
  for (double h : {1e-2, 1e-4, 1e-6}) {
    const double d1 = ((*k)(h) - (*k)(0)) / h;
    EXPECT_NEAR(d1, h * std::log(h), 1e-12) << "h = " << h;
    const double r = 1e3 * h, e = 1e-3 * r;  // second difference at r, far from rounding
    const double d2 = ((*k)(r + e) - 2 * (*k)(r) + (*k)(r - e)) / (e * e);
    EXPECT_NEAR(d2, 2 * std::log(r) + 3, 1e-3) << "r = " << r;
    if (h < 1e-2) {
      EXPECT_LT(d2, previous - 9);  // 2 log(100) = 9.2 more negative each step
    }
    previous = d2;
  }
}

}  // namespace
}  // namespace fae
