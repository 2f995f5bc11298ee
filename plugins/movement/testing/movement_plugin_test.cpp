// The shared plumbing of the movement plugins (movement_plugin.hpp): tabulation borders and
// entries, parameters, and the final check of a rule.
#include <gtest/gtest.h>

#include <cmath>

#include "../movement_plugin.hpp"
#include "movement_testing.hpp"

namespace fae {
namespace {

using namespace movement_testing;
using namespace movement_plugin;

// The effect of value F of a one-vertex, one-value rule.
double effect(const Rule& rule, double F) {
  std::vector<double> c(static_cast<std::size_t>(rule.intervals()));
  interval_coverage(rule, F, c);
  double sum = 0;
  for (std::size_t k = 0; k < c.size(); ++k) sum += c[k] * rule.table[k];
  return sum;
}

TEST(MovementPlugin, UniformBordersAreSymmetricAndHoldZero) {
  Tabulation t{100, 4, 0, 64};
  const std::vector<double> b = tabulation_borders(t, 1, [](double, double) { return 1.0; });
  const std::vector<double> expected = {-100, -75, -50, -25, 0, 25, 50, 75, 100};
  EXPECT_EQ(b, expected);
}

TEST(MovementPlugin, RefinementMeetsTheToleranceAndKeepsBreaks) {
  // A kinked law: f(F) = sqrt(max(0, 30 - F)) - sqrt(30), flat beyond F = 30.
  auto f = [](double F) { return std::sqrt(std::max(0.0, 30 - F)) - std::sqrt(30.0); };
  auto interval_error = [&](double a, double b) {
    double worst = 0;
    for (double s : kErrorSamples)
      worst = std::max(worst, std::abs(f(a) + s * (f(b) - f(a)) - f(a + s * (b - a))));
    return worst;
  };
  Tabulation t{100, 4, 1e-3, 4096};
  const std::vector<double> b = tabulation_borders(t, 1, interval_error, {30});
  ASSERT_TRUE(std::is_sorted(b.begin(), b.end()));
  EXPECT_EQ(std::adjacent_find(b.begin(), b.end()), b.end());
  EXPECT_NE(std::find(b.begin(), b.end(), 0.0), b.end());
  EXPECT_NE(std::find(b.begin(), b.end(), 30.0), b.end());
  for (double x : b) EXPECT_EQ(x, static_cast<double>(static_cast<float>(x)));
  for (std::size_t k = 0; k + 1 < b.size(); ++k) EXPECT_LE(interval_error(b[k], b[k + 1]), 1e-3) << b[k];
  EXPECT_LT(b.size(), 4096u);
  // The negative side is smooth there: refined less than the positive one.
  const auto negative = std::count_if(b.begin(), b.end(), [](double x) { return x < 0; });
  const auto positive = std::count_if(b.begin(), b.end(), [](double x) { return x > 0; });
  EXPECT_LT(negative, positive);

  // The cap stops the refinement.
  t.max_intervals = 20;
  EXPECT_EQ(tabulation_borders(t, 1, interval_error, {30}).size(), 21u);
}

TEST(MovementPlugin, TabulatedEntriesReproduceTheLawAtTheBorders) {
  auto f = [](double F) { return std::sin(F / 40); };
  Rule rule;
  rule.kind = RuleKind::rotation;
  rule.vertices = {0};
  const std::vector<double> borders = {-90, -30, -7.5, 0, 12, 60, 75};
  tabulate(rule, borders, 1, [&](double F, std::vector<double>& out) { out[0] = f(F); });
  ASSERT_EQ(rule.intervals(), 6);
  for (double b : borders) EXPECT_NEAR(effect(rule, b), f(b), 1e-6) << b;
  // Linear between borders, and beyond the outer ones with the outer slopes.
  EXPECT_NEAR(effect(rule, 36), 0.5 * (f(12) + f(60)), 1e-6);
  EXPECT_NEAR(effect(rule, 90), f(75) + 15 * (f(75) - f(60)) / 15, 1e-6);
  EXPECT_NEAR(effect(rule, -120), f(-90) - 30 * (f(-30) - f(-90)) / 60, 1e-6);
}

TEST(MovementPlugin, FinishedRejectsNonFiniteEntries) {
  const Case c = head_case(4);
  const MovementInput in = c.input();
  Rule rule = start_rule(in, RuleKind::displacement, RuleStage::local);
  linear_table(rule, 100, rule.vertices.size(), [](std::size_t, float* t) { t[0] = t[1] = t[2] = 1; });
  ASSERT_TRUE(finished("test", in, rule));
  rule.table[3 * 2 * 5 + 3 + 1] = std::numeric_limits<float>::quiet_NaN();  // vertex 5, interval 1
  auto bad = finished("test", in, rule);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().code, ErrorCode::numerical);
  EXPECT_TRUE(has(bad.error().message, "movement test, FAP 4 lower_t_midlip")) << bad.error().message;
  EXPECT_TRUE(has(bad.error().message, "vertex " + std::to_string(c.domain[5]) + " in interval 1"))
      << bad.error().message;
  rule.table.pop_back();
  EXPECT_FALSE(finished("test", in, rule));
}

TEST(MovementPlugin, Parameters) {
  Case c = head_case(3);
  c.params["intervals"] = 2.5;
  c.params["tolerance"] = -1;
  const MovementInput in = c.input();
  auto n = int_param("test", in, "intervals", 16, 1, 100);
  ASSERT_FALSE(n);
  EXPECT_TRUE(has(n.error().message, "parameter intervals = 2.5: expected a whole number in [1, 100]"))
      << n.error().message;
  auto t = real_param("test", in, "tolerance", 1, 0, 10);
  ASSERT_FALSE(t);
  EXPECT_TRUE(has(t.error().message, "parameter tolerance = -1")) << t.error().message;
  auto absent = real_param("test", in, "absent", 0.5, 0, 1);
  ASSERT_TRUE(absent);
  EXPECT_EQ(*absent, 0.5);
}

}  // namespace
}  // namespace fae
