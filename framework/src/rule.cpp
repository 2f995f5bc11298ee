#include "fae/rule.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <vector>

namespace fae {

void interval_coverage(const Rule& rule, double F, std::span<double> c) {
  const int n = rule.intervals();
  const double inf = std::numeric_limits<double>::infinity();
  for (int k = 0; k < n; ++k) {
    // The outer intervals extend to infinity.
    const double a = k == 0 ? -inf : rule.borders[static_cast<std::size_t>(k)];
    const double b = k == n - 1 ? inf : rule.borders[static_cast<std::size_t>(k) + 1];
    double covered = 0;
    if (F > 0)
      covered = std::max(0.0, std::min(F, b) - std::max(0.0, a));
    else if (F < 0)
      covered = -std::max(0.0, std::min(0.0, b) - std::max(F, a));
    c[static_cast<std::size_t>(k)] = covered;
  }
}

void apply_rule_reference(const Rule& rule, double F, MatrixX3d& V) {
  const int n = rule.intervals(), e = rule.entry_size();
  std::vector<double> cov(static_cast<std::size_t>(n));
  interval_coverage(rule, F, cov);
  for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
    const float* t = rule.table.data() + i * static_cast<std::size_t>(n * e);
    const Eigen::Index v = rule.vertices[i];
    if (rule.kind == RuleKind::displacement) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      for (int k = 0; k < n; ++k)
        d += cov[static_cast<std::size_t>(k)] * Eigen::Vector3d(t[3 * k], t[3 * k + 1], t[3 * k + 2]);
      V.row(v) += d.transpose();
    } else {
      double angle = 0;
      for (int k = 0; k < n; ++k) angle += cov[static_cast<std::size_t>(k)] * t[k];
      const Eigen::Vector3d pivot = rule.pivot.cast<double>();
      const Eigen::AngleAxisd R(angle, rule.axis.cast<double>().normalized());
      const Eigen::Vector3d p = V.row(v).transpose();
      V.row(v) = (pivot + R * (p - pivot)).transpose();
    }
  }
}

}  // namespace fae
