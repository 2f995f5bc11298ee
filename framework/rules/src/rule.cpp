#include "fae/rules/rule.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace fae {
namespace {

bool separable_table(const Rule& r, std::vector<float>& profile, std::vector<float>& scale) {
  const std::size_t n = r.vertices.size();
  const int K = r.intervals();
  std::size_t ref = 0;
  double best = -1;
  for (std::size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int k = 0; k < K; ++k)
      s += std::abs(r.table[i * static_cast<std::size_t>(K) + static_cast<std::size_t>(k)]);
    if (s > best) best = s, ref = i;
  }
  if (best <= 0) return false;
  const float* p = &r.table[ref * static_cast<std::size_t>(K)];
  double pp = 0;
  for (int k = 0; k < K; ++k) pp += double(p[k]) * p[k];
  scale.assign(n, 0.0f);
  for (std::size_t i = 0; i < n; ++i) {
    const float* t = &r.table[i * static_cast<std::size_t>(K)];
    double tp = 0;
    for (int k = 0; k < K; ++k) tp += double(t[k]) * p[k];
    const double s = tp / pp;
    for (int k = 0; k < K; ++k)
      if (std::abs(t[k] - s * p[k]) > 1e-6 * std::sqrt(pp) + 1e-12) return false;
    scale[i] = static_cast<float>(s);
  }
  float smax = 0;
  for (float s : scale) smax = std::max(smax, std::abs(s));
  for (float& s : scale) s /= smax;
  profile.assign(p, p + K);
  for (float& v : profile) v *= smax;
  return true;
}

// A separable rotation rule with its scales brought to [-1, 1] (the profile takes the factor).
bool shared_scale(const Rule& r, std::vector<float>& profile, std::vector<float>& scale) {
  float smax = 0;
  for (float s : r.table) smax = std::max(smax, std::abs(s));
  if (!(smax > 0)) return false;
  scale = r.table;
  for (float& s : scale) s /= smax;
  profile = r.profile;
  for (float& v : profile) v *= smax;
  return true;
}

}  // namespace

bool turn_profile(const Rule& r, std::vector<float>& profile, std::vector<float>& scale) {
  if (r.kind != RuleKind::rotation) return false;
  return r.separable() ? shared_scale(r, profile, scale) : separable_table(r, profile, scale);
}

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

Eigen::Vector3d rule_place(const Rule& rule, std::size_t i, const Eigen::Vector3d& p,
                           std::span<const double> coverage) {
  const int n = rule.intervals();
  if (rule.kind == RuleKind::displacement) {
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    for (int k = 0; k < n; ++k)
      d += coverage[static_cast<std::size_t>(k)] *
           Eigen::Vector3d(rule.entry(i, k, 0), rule.entry(i, k, 1), rule.entry(i, k, 2));
    return p + d;
  }
  double angle = 0;
  for (int k = 0; k < n; ++k) angle += coverage[static_cast<std::size_t>(k)] * rule.entry(i, k, 0);
  const Eigen::Vector3d pivot = rule.pivot.cast<double>();
  return pivot + Eigen::AngleAxisd(angle, rule.axis.cast<double>().normalized()) * (p - pivot);
}

void apply_rule_reference(const Rule& rule, double F, MatrixX3d& V) {
  std::vector<double> cov(static_cast<std::size_t>(rule.intervals()));
  interval_coverage(rule, F, cov);
  for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
    const Eigen::Index v = rule.vertices[i];
    V.row(v) = rule_place(rule, i, V.row(v).transpose(), cov).transpose();
  }
}

Eigen::Vector3d rule_effect(const Rule& rule, int vertex, const Eigen::Vector3d& neutral, double F) {
  const auto it = std::find(rule.vertices.begin(), rule.vertices.end(), vertex);
  if (it == rule.vertices.end()) return neutral;
  std::vector<double> cov(static_cast<std::size_t>(rule.intervals()));
  interval_coverage(rule, F, cov);
  return rule_place(rule, static_cast<std::size_t>(it - rule.vertices.begin()), neutral, cov);
}

namespace {

// hold_outside for one side: side +1 holds above limit (>= 0), -1 below it (<= 0).
void hold_side(Rule& rule, float limit, int side) {
  std::vector<float>& b = rule.borders;
  const std::size_t e = static_cast<std::size_t>(rule.entry_size());
  // Splits the interval holding x (an outer one when x is beyond the borders): both halves keep
  // its entries.
  auto split = [&](float x) {
    const int K = rule.intervals();
    const int k =
        std::clamp(static_cast<int>(std::upper_bound(b.begin(), b.end(), x) - b.begin()) - 1, 0, K - 1);
    b.insert(std::upper_bound(b.begin(), b.end(), x), x);
    const std::size_t ku = static_cast<std::size_t>(k);
    if (rule.separable()) {
      rule.profile.insert(rule.profile.begin() + static_cast<std::ptrdiff_t>(ku), rule.profile[ku]);
    } else {
      const std::size_t n = rule.vertices.size(), old = static_cast<std::size_t>(K) * e;
      std::vector<float> table(n * (old + e));
      for (std::size_t i = 0; i < n; ++i) {
        const float* from = rule.table.data() + i * old;
        float* to = table.data() + i * (old + e);
        std::copy(from, from + (ku + 1) * e, to);
        std::copy(from + ku * e, from + old, to + (ku + 1) * e);
      }
      rule.table = std::move(table);
    }
  };
  // An outer interval extends to infinity, whatever its outer border: a limit beyond the
  // borders gets a border beyond it too, so that an interval lies wholly past the limit.
  if (side > 0 ? limit > b.back() : limit < b.front())
    split(limit), split(limit + side * std::max(1.0f, std::abs(limit)));
  else if (std::find(b.begin(), b.end(), limit) == b.end())
    split(limit);
  // Zero the intervals past the limit.
  const int K = rule.intervals();
  for (int k = 0; k < K; ++k) {
    const float a = b[static_cast<std::size_t>(k)], c = b[static_cast<std::size_t>(k) + 1];
    const bool past = side > 0 ? a >= limit : c <= limit;
    if (!past) continue;
    if (rule.separable()) {
      rule.profile[static_cast<std::size_t>(k)] = 0;
    } else {
      const std::size_t stride = static_cast<std::size_t>(K) * e;
      for (std::size_t i = 0; i < rule.vertices.size(); ++i)
        std::fill_n(rule.table.data() + i * stride + static_cast<std::size_t>(k) * e, e, 0.0f);
    }
  }
  if (side > 0)
    rule.high = std::min(rule.high, limit);
  else
    rule.low = std::max(rule.low, limit);
}

}  // namespace

void hold_outside(Rule& rule, float low, float high) {
  // At the rule's own limit too: the intervals past it are zeroed exactly.
  if (std::isfinite(high) && high <= rule.high) hold_side(rule, std::max(high, 0.0f), 1);
  if (std::isfinite(low) && low >= rule.low) hold_side(rule, std::min(low, 0.0f), -1);
}

Rule join_sides(const Rule& negative, const Rule& positive) {
  Rule out = negative;
  const std::size_t e = static_cast<std::size_t>(negative.entry_size());
  // Each side's intervals: those of `negative` that end at or below 0, of `positive` from 0 up.
  const auto zero_n = static_cast<std::size_t>(
      std::find(negative.borders.begin(), negative.borders.end(), 0.0f) - negative.borders.begin());
  const auto zero_p = static_cast<std::size_t>(
      std::find(positive.borders.begin(), positive.borders.end(), 0.0f) - positive.borders.begin());
  out.borders.assign(negative.borders.begin(),
                     negative.borders.begin() + static_cast<std::ptrdiff_t>(zero_n));
  out.borders.insert(out.borders.end(), positive.borders.begin() + static_cast<std::ptrdiff_t>(zero_p),
                     positive.borders.end());
  const std::size_t below = zero_n, above = positive.borders.size() - 1 - zero_p, K = below + above;
  // The vertices: `negative`'s, then those only `positive` moves, in its order.
  std::vector<std::int32_t> sorted_n(negative.vertices);
  std::sort(sorted_n.begin(), sorted_n.end());
  out.vertices = negative.vertices;
  for (std::int32_t v : positive.vertices)
    if (!std::binary_search(sorted_n.begin(), sorted_n.end(), v)) out.vertices.push_back(v);
  std::vector<std::size_t> slot_p(out.vertices.size(), SIZE_MAX);
  {
    std::vector<std::pair<std::int32_t, std::size_t>> at(positive.vertices.size());
    for (std::size_t q = 0; q < at.size(); ++q) at[q] = {positive.vertices[q], q};
    std::sort(at.begin(), at.end());
    for (std::size_t i = 0; i < out.vertices.size(); ++i) {
      const auto it = std::lower_bound(at.begin(), at.end(), std::make_pair(out.vertices[i], std::size_t{0}));
      if (it != at.end() && it->first == out.vertices[i]) slot_p[i] = it->second;
    }
  }
  out.table.assign(out.vertices.size() * K * e, 0.0f);
  const std::size_t stride_n = static_cast<std::size_t>(negative.intervals()) * e,
                    stride_p = static_cast<std::size_t>(positive.intervals()) * e;
  for (std::size_t i = 0; i < out.vertices.size(); ++i) {
    float* row = out.table.data() + i * K * e;
    if (i < negative.vertices.size()) std::copy_n(negative.table.data() + i * stride_n, below * e, row);
    if (slot_p[i] != SIZE_MAX)
      std::copy_n(positive.table.data() + slot_p[i] * stride_p + zero_p * e, above * e, row + below * e);
  }
  out.low = negative.low;
  out.high = positive.high;
  return out;
}

std::array<double, 2> exact_range(std::span<const Rule> rules, int fap) {
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  for (const Rule& r : rules)
    if (r.fap == fap) low = std::max(low, double(r.low)), high = std::min(high, double(r.high));
  return {low, high};
}

}  // namespace fae
