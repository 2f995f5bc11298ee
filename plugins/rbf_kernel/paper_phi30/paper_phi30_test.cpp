// paper_phi30: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_paper_phi30();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_paper_phi30()); }

TEST(PaperPhi30, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"published", true, -1, true, 1, 0});
}

TEST(PaperPhi30, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 5.0},
                                         {0.25, 0.11709170043468475},
                                         {0.5, 0.0052490234375},
                                         {0.75, 2.0638108253479004e-05},
                                         {0.9, -3.56845e-08}});
}

TEST(PaperPhi30, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(PaperPhi30, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

TEST(PaperPhi30, DefiniteOnRandomPointSets) {
  rbf_testing::expect_definite_on_random_sets(*kernel(), {10, 40, 120}, {0.25, 0.6, 1.5});
}

// The published form is C^0 whatever the paper says: phi'(0) = -70 (a cone point of phi(|x|)),
// while the edge factor makes it C^6 at r = 1.
TEST(PaperPhi30, ConeAtTheOriginSmoothAtTheEdge) {
  const auto s = rbf_testing::measure_smoothness(*kernel(), 9);
  EXPECT_EQ(s.origin, 0) << s.report;
  EXPECT_EQ(s.edge, 6) << s.report;
  const auto d = rbf_testing::one_sided_derivatives(*kernel(), 0, 1, 1);
  EXPECT_NEAR(d.at_start[1], -70, 1e-8);
}

// Positive definite on R^3 as far as tested: the transform is positive on (0, 400], and beyond
// it is dominated by -8 pi phi'(0) / w^4 > 0 (the cone at the origin); w^4 F(w) approaches it.
TEST(PaperPhi30, FourierTransformIsPositive) {
  auto k = kernel();
  for (double w = 0.25; w <= 400; w += 0.25)
    EXPECT_GT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
  const double tail = -8 * 3.141592653589793 * (-70);
  EXPECT_NEAR(std::pow(400.0, 4) * rbf_testing::fourier_transform_3d(*k, 400), tail, 0.02 * tail);
}

}  // namespace
}  // namespace fae
