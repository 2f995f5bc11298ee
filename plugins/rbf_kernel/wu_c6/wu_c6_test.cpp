// wu_c6: its declarations, values, support, measured smoothness and definiteness
// (docs/rbf-kernels.md). Common tests first, then the kernel's own facts.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>

#include "rbf_kernel_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_wu_c6();

namespace {

std::unique_ptr<RbfKernel> kernel() { return rbf_testing::make(builtin_descriptor_wu_c6()); }

TEST(WuC6, Declarations) {
  auto k = kernel();
  ASSERT_TRUE(k);
  rbf_testing::expect_declarations(*k, {"wu", true, -1, false, 0, 6});
}

TEST(WuC6, ValuesMatchTheFormula) {
  rbf_testing::expect_values(*kernel(), {{0.0, 5.0},
                                         {0.25, 3.0420052260160446},
                                         {0.5, 0.5750732421875},
                                         {0.75, 0.011671796441078186},
                                         {0.9, 3.15063455e-05}});
}

TEST(WuC6, ZeroAtAndBeyondTheSupport) { rbf_testing::expect_zero_beyond_support(*kernel()); }

TEST(WuC6, DeclaredSmoothnessIsTheMeasuredOne) { rbf_testing::expect_declared_smoothness(*kernel()); }

// Wu's psi_{0,3} is positive definite on R^1 only: its 3D Fourier transform changes sign
// (first below zero near w = 14).
TEST(WuC6, FourierTransformIsNegativeAroundW15) {
  auto k = kernel();
  EXPECT_GT(rbf_testing::fourier_transform_3d(*k, 10), 0.0);
  for (double w : {14.5, 15.0, 16.0}) EXPECT_LT(rbf_testing::fourier_transform_3d(*k, w), 0.0) << "w = " << w;
}

// A point set where its matrix is not positive definite: the 8 x 8 x 8 lattice of spacing
// 0.2 rho (512 points) has a negative eigenvalue, far above rounding (~1e-13 x the largest).
TEST(WuC6, NotPositiveDefiniteOnALattice) {
  auto k = kernel();
  const Eigen::MatrixXd x = rbf_testing::lattice_points(8, 0.2);
  auto [lo, hi] =
      rbf_testing::restricted_eigenvalues(rbf_testing::kernel_matrix(*k, x, 1), Eigen::MatrixXd(512, 0));
  EXPECT_LT(lo, -1e-6 * hi) << "eigenvalues in [" << lo << ", " << hi << "]";
}

// Random point sets in the unit cube (fixed seeds) do not find it.
TEST(WuC6, PositiveOnSmallRandomSets) {
  auto k = kernel();
  for (unsigned seed : {1u, 2u, 3u})
    for (double support : {0.25, 0.6}) {
      const Eigen::MatrixXd x = rbf_testing::random_points(120, 3, seed);
      auto [lo, hi] = rbf_testing::restricted_eigenvalues(rbf_testing::kernel_matrix(*k, x, support),
                                                          Eigen::MatrixXd(120, 0));
      EXPECT_GT(lo, 0.0) << "seed " << seed << ", support " << support << ": [" << lo << ", " << hi << "]";
    }
}

}  // namespace
}  // namespace fae
