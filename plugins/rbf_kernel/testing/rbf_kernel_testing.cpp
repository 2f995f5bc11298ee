#include "rbf_kernel_testing.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace fae::rbf_testing {

std::unique_ptr<RbfKernel> make(const PluginDescriptor& descriptor) {
  return std::unique_ptr<RbfKernel>(static_cast<RbfKernel*>(descriptor.create()));
}

void expect_declarations(const RbfKernel& kernel, const rbf_plugin::Traits& expected) {
  EXPECT_STREQ(kernel.family(), expected.family);
  EXPECT_EQ(kernel.compact(), expected.compact);
  EXPECT_EQ(kernel.polynomial_degree(), expected.polynomial_degree);
  EXPECT_EQ(kernel.positive_definite(), expected.positive_definite);
  EXPECT_EQ(kernel.definiteness_sign(), expected.definiteness_sign);
  EXPECT_EQ(kernel.smoothness(), expected.smoothness);
}

namespace {

constexpr int kNodes = 14;

double chebyshev_sum(const std::vector<double>& c, double t) {  // Clenshaw
  double b1 = 0, b2 = 0;
  for (std::size_t n = c.size(); n-- > 1;) {
    const double b0 = 2 * t * b1 - b2 + c[n];
    b2 = b1;
    b1 = b0;
  }
  return t * b1 - b2 + c[0];
}

}  // namespace

OneSided one_sided_derivatives(const RbfKernel& kernel, double a, double b, int max_order) {
  std::vector<double> r(kNodes), f(kNodes);
  for (int j = 0; j < kNodes; ++j)
    r[j] = (a + b) / 2 + (b - a) / 2 * std::cos(std::numbers::pi * (j + 0.5) / kNodes);
  kernel.evaluate(r, f);
  std::vector<double> c(kNodes, 0.0);
  for (int n = 0; n < kNodes; ++n) {
    for (int j = 0; j < kNodes; ++j) c[n] += f[j] * std::cos(n * std::numbers::pi * (j + 0.5) / kNodes);
    c[n] *= 2.0 / kNodes;
  }
  c[0] /= 2;
  OneSided out;
  double amplification = std::numeric_limits<double>::epsilon();
  for (double v : f)
    amplification = std::max(amplification, std::numeric_limits<double>::epsilon() * std::fabs(v));
  for (int k = 0; k <= max_order; ++k) {
    out.noise.push_back(amplification);
    // Markov's inequality for the interpolant of the rounding errors (degree kNodes - 1).
    amplification *= double(kNodes * kNodes - k * k) / (2 * k + 1) * 2 / (b - a);
    double start = 0, end = 0;
    for (int n = 0; n < kNodes; ++n) {
      end += c[n];
      start += (n % 2 ? -1 : 1) * c[n];
    }
    double scale = 0;
    for (int s = 0; s <= 400; ++s) scale = std::max(scale, std::fabs(chebyshev_sum(c, -1 + s / 200.0)));
    out.at_start.push_back(start);
    out.at_end.push_back(end);
    out.scale.push_back(scale);
    std::vector<double> d(kNodes + 1, 0.0);
    for (int n = kNodes - 1; n >= 1; --n) d[n - 1] = d[n + 1] + 2.0 * n * c[n];
    d[0] /= 2;
    for (int n = 0; n < kNodes; ++n) c[n] = d[n] * 2 / (b - a);
  }
  return out;
}

Smoothness measure_smoothness(const RbfKernel& kernel, int max_order, double end) {
  Smoothness s;
  const OneSided d0 = one_sided_derivatives(kernel, 0, kernel.compact() ? 1.0 : end, max_order + 1), &d1 = d0;
  auto classify = [&](double value, double scale, double noise, const char* where, int k) {
    const double rel = scale > 0 ? std::fabs(value) / scale : 0;
    s.report += fmt::format("  phi^({})({}) = {:.6g} (scale {:.3g}, rounding bound {:.3g})\n", k, where,
                            value, scale, noise);
    if (std::fabs(value) <= std::max(1e-7 * scale, 64 * noise)) return 0;
    if (std::fabs(value) >= std::max(1e-5 * scale, 1e4 * noise)) return 1;
    s.ambiguous.push_back(fmt::format("phi^({})({}) = {:.3g}, {:.3g} of its scale", k, where, value, rel));
    return 1;
  };
  for (int k = 1; k <= max_order + 1 && s.origin < 0; k += 2)
    if (classify(d0.at_start[k], d0.scale[k], d0.noise[k], "0+", k)) s.origin = k - 1;
  if (kernel.compact())
    for (int k = 0; k <= max_order + 1 && s.edge < 0; ++k)
      if (classify(d1.at_end[k], d1.scale[k], d1.noise[k], "1-", k)) s.edge = k - 1;
  if (s.origin < 0)
    s.overall = s.edge;
  else if (s.edge < 0)
    s.overall = s.origin;
  else
    s.overall = std::min(s.origin, s.edge);
  return s;
}

Eigen::MatrixXd random_points(int n, int dim, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0, 1);
  Eigen::MatrixXd p(n, dim);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < dim; ++j) p(i, j) = u(rng);
  return p;
}

Eigen::MatrixXd lattice_points(int n, double spacing) {
  Eigen::MatrixXd p(n * n * n, 3);
  int row = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) p.row(row++) = spacing * Eigen::RowVector3d(i, j, k);
  return p;
}

Eigen::MatrixXd kernel_matrix(const RbfKernel& kernel, const Eigen::MatrixXd& points, double support) {
  const Eigen::Index n = points.rows();
  std::vector<double> r(static_cast<std::size_t>(n * n)), phi(r.size());
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j)
      r[static_cast<std::size_t>(i * n + j)] = (points.row(i) - points.row(j)).norm() / support;
  kernel.evaluate(r, phi);
  Eigen::MatrixXd a(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < n; ++j) a(i, j) = phi[static_cast<std::size_t>(i * n + j)];
  return a;
}

Eigen::MatrixXd polynomial_matrix(const Eigen::MatrixXd& points, int degree) {
  if (degree < 0) return Eigen::MatrixXd(points.rows(), 0);
  Eigen::MatrixXd p(points.rows(), degree == 0 ? 1 : 1 + points.cols());
  p.col(0).setOnes();
  if (degree >= 1) p.rightCols(points.cols()) = points;
  return p;
}

std::pair<double, double> restricted_eigenvalues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& p) {
  Eigen::MatrixXd q;
  if (p.cols() == 0) {
    q = Eigen::MatrixXd::Identity(a.rows(), a.rows());
  } else {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(p);
    Eigen::MatrixXd full = qr.householderQ();
    q = full.rightCols(a.rows() - p.cols());
  }
  Eigen::MatrixXd b = q.transpose() * a * q;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(b, Eigen::EigenvaluesOnly);
  return {es.eigenvalues()(0), es.eigenvalues()(es.eigenvalues().size() - 1)};
}

double lattice_sum_of_entries(const RbfKernel& kernel, int n, double spacing) {
  const int reach = static_cast<int>(std::ceil(1 / spacing));
  double sum = 0;
  for (int a = -reach; a <= reach; ++a)
    for (int b = -reach; b <= reach; ++b)
      for (int c = -reach; c <= reach; ++c) {
        const double pairs = double(std::max(0, n - std::abs(a))) * std::max(0, n - std::abs(b)) *
                             std::max(0, n - std::abs(c));
        if (pairs > 0) sum += pairs * kernel(spacing * std::sqrt(double(a * a + b * b + c * c)));
      }
  return sum;
}

double fourier_transform_3d(const RbfKernel& kernel, double omega) {
  // Composite 8-point Gauss-Legendre on [0, 1], 200 panels.
  static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                  0.9602898564975363};
  static constexpr double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                  0.1012285362903763};
  constexpr int panels = 200;
  std::vector<double> r, phi;
  for (int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) / panels, half = 0.5 / panels;
    for (int i = 0; i < 4; ++i) {
      r.push_back(mid - half * x[i]);
      r.push_back(mid + half * x[i]);
    }
  }
  phi.resize(r.size());
  kernel.evaluate(r, phi);
  double sum = 0;
  for (std::size_t i = 0; i < r.size(); ++i)
    sum += w[(i / 2) % 4] * (0.5 / panels) * phi[i] * r[i] * std::sin(omega * r[i]);
  return 4 * std::numbers::pi / omega * sum;
}

void expect_declared_smoothness(const RbfKernel& kernel, int max_order, double end) {
  const Smoothness s = measure_smoothness(kernel, max_order, end);
  EXPECT_TRUE(s.ambiguous.empty()) << fmt::format("{}", fmt::join(s.ambiguous, "; ")) << "\n" << s.report;
  EXPECT_EQ(kernel.smoothness(), s.overall) << "measured: origin C^" << s.origin << ", edge C^" << s.edge
                                            << " (-1: smooth to order " << max_order << ")\n"
                                            << s.report;
}

void expect_definite_on_random_sets(const RbfKernel& kernel, const std::vector<int>& sizes,
                                    const std::vector<double>& supports) {
  const int sign = kernel.definiteness_sign();
  ASSERT_NE(sign, 0) << "the kernel declares no definiteness";
  for (unsigned seed : {1u, 2u, 3u})
    for (int n : sizes)
      for (double support : supports) {
        const Eigen::MatrixXd x = random_points(n, 3, seed);
        const Eigen::MatrixXd a = kernel_matrix(kernel, x, support);
        const Eigen::MatrixXd p = polynomial_matrix(x, kernel.polynomial_degree());
        auto [lo, hi] = restricted_eigenvalues(sign * a, p);
        EXPECT_GT(lo, 1e-11 * std::max(std::fabs(lo), std::fabs(hi)))
            << "seed " << seed << ", " << n << " points, support " << support << ": eigenvalues of " << sign
            << " * A on {P^T w = 0} range over [" << lo << ", " << hi << "]";
      }
}

void expect_zero_beyond_support(const RbfKernel& kernel) {
  ASSERT_TRUE(kernel.compact());
  const std::vector<double> r = {
      1.0, std::nextafter(1.0, 2.0), 1.5, 7.0, 1e300, std::numeric_limits<double>::infinity()};
  std::vector<double> phi(r.size(), -1.0);
  kernel.evaluate(r, phi);
  for (std::size_t i = 0; i < r.size(); ++i) EXPECT_EQ(phi[i], 0.0) << "r = " << r[i];
  EXPECT_GT(std::fabs(kernel(std::nextafter(1.0, 0.0))), 0.0) << "phi(1-) should be tiny, not zero";
  EXPECT_TRUE(std::isnan(kernel(std::numeric_limits<double>::quiet_NaN())));
}

void expect_values(const RbfKernel& kernel, const std::vector<std::pair<double, double>>& r_phi,
                   double relative_tolerance) {
  std::vector<double> r, phi(r_phi.size());
  for (auto [x, v] : r_phi) r.push_back(x);
  kernel.evaluate(r, phi);  // one batch
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double want = r_phi[i].second;
    EXPECT_NEAR(phi[i], want, relative_tolerance * std::max(1.0, std::fabs(want))) << "phi(" << r[i] << ")";
    EXPECT_EQ(kernel(r[i]), phi[i]) << "single and batched evaluation differ at r = " << r[i];
  }
}

}  // namespace fae::rbf_testing
