// paper_phi31: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_paper_phi31();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_paper_phi31()); }

TEST(PaperPhi31, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"published", true, -1, true, 1, 0});
}

TEST(PaperPhi31, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 6.0},
                                         {0.25, 0.1979663372039795},
                                         {0.5, 0.01904296875},
                                         {0.75, 0.0007460117340087891},
                                         {0.9, 4.26255e-06}});
}

TEST(PaperPhi31, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(PaperPhi31, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

TEST(PaperPhi31, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.25, 0.6, 1.5});
}

// The published form is C^0 whatever the paper says: phi'(0) = -72 (a cone point of phi(|x|)),
// while the edge factor makes it C^5 at r = 1.
TEST(PaperPhi31, ConeAtTheOriginSmoothAtTheEdge) {
  const auto s = rbf_testing::measure_smoothness(*kernel(), 9);
  EXPECT_EQ(s.origin, 0) << s.report;
  EXPECT_EQ(s.edge, 5) << s.report;
  const auto d = rbf_testing::one_sided_derivatives(*kernel(), 0, 1, 1);
  EXPECT_NEAR(d.at_start[1], -72, 1e-8);
}

// Positive definite on R^3 as far as tested: the transform is positive on (0, 400], and beyond
// it is dominated by -8 pi phi'(0) / w^4 > 0 (the cone at the origin); w^4 F(w) approaches it.
TEST(PaperPhi31, FourierTransformIsPositive) {
  auto k = kernel();
  for (double w = 0.25; w <= 400; w += 0.25)
    EXPECT_GT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
  const double tail = -8 * 3.141592653589793 * (-72);
  EXPECT_NEAR(std::pow(400.0, 4) * rbf_testing::fourier_transform_3d(*k, 400), tail, 0.02 * tail);
}

}  // namespace
}  // namespace fae
