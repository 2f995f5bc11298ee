// paper_phi32: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_paper_phi32();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_paper_phi32()); }

TEST(PaperPhi32, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"published", true, -1, false, 0, 0});
}

TEST(PaperPhi32, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 8.0},
                                         {0.25, 0.14924240112304688},
                                         {0.5, -0.087890625},
                                         {0.75, -0.003871917724609375},
                                         {0.9, -4.0645e-05}});
}

TEST(PaperPhi32, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(PaperPhi32, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

// As printed, phi_{3,2} is negative on about 0.283 < r < 1.
TEST(PaperPhi32, NegativeOnMostOfItsSupport) {
  auto k = kernel();
  EXPECT_GT((*k)(0.28), 0.0);
  for (double r : {0.29, 0.4, 0.5, 0.7, 0.9, 0.99}) EXPECT_LT((*k)(r), 0.0) << "r = " << r;
  EXPECT_LT((*k)(0.5), -0.08);
}

// Its integral over R^3 (the Fourier transform at 0) is negative: 4 pi * (-0.0017677).
TEST(PaperPhi32, FourierTransformIsNegativeAtLowFrequencies) {
  auto k = kernel();
  for (double w : {0.1, 1.0, 2.0, 2.5})
    EXPECT_LT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
  EXPECT_NEAR(rbf_testing::fourier_transform_3d(*k, 1e-4), 4 * 3.141592653589793 * (-0.0017676767676767678),
              1e-8);
}

// So it is not positive definite: on the 23 x 23 x 23 lattice of spacing 0.1 rho (12167 points)
// the vector of ones has 1^T A 1 < 0, so A has a negative eigenvalue.
TEST(PaperPhi32, NotPositiveDefiniteOnALattice) {
  auto k = kernel();
  // The offset count is the sum of all entries of the matrix: checked on a small lattice.
  const Eigen::MatrixXd small = rbf_testing::lattice_points(6, 0.1);
  EXPECT_NEAR(rbf_testing::lattice_sum_of_entries(*k, 6, 0.1), rbf_testing::kernel_matrix(*k, small, 1).sum(),
              1e-9 * rbf_testing::kernel_matrix(*k, small, 1).sum());
  const double sum = rbf_testing::lattice_sum_of_entries(*k, 23, 0.1);
  EXPECT_LT(sum / (23.0 * 23 * 23), -0.5) << "1^T A 1 = " << sum;
  // Smaller lattices of the same spacing are still positive: the failure needs a point set
  // wider than about twice the support.
  EXPECT_GT(rbf_testing::lattice_sum_of_entries(*k, 14, 0.1), 0.0);
}

// Random point sets in the unit cube (fixed seeds) do not find the failure.
TEST(PaperPhi32, PositiveOnSmallRandomSets) {
  auto k = kernel();
  for (unsigned seed : {1u, 2u, 3u})
    for (double support : {0.25, 0.6, 1.5}) {
      const Eigen::MatrixXd x = rbf_testing::random_points(120, 3, seed);
      auto [lo, hi] = rbf_testing::restricted_eigenvalues(rbf_testing::kernel_matrix(*k, x, support),
                                                          Eigen::MatrixXd(120, 0));
      EXPECT_GT(lo, 0.0) << "seed " << seed << ", support " << support << ": [" << lo << ", " << hi << "]";
    }
}

}  // namespace
}  // namespace fae
