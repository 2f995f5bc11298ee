// tongue_roll: 6.3 and 6.4 rise symmetrically by the FAP's angle about the midline, 6.2 and the
// midline stay, the angle grows across the tongue and is the same on both sides.
#include <gtest/gtest.h>

#include <cmath>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_tongue_roll();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_tongue_roll()); }

// The signed angle vertex v turned about the z axis through pivot.
double turned(const MatrixX3d& V0, const MatrixX3d& V, int v, const Eigen::Vector3d& pivot) {
  const Eigen::Vector2d a(V0(v, 0) - pivot.x(), V0(v, 1) - pivot.y()),
      b(V(v, 0) - pivot.x(), V(v, 1) - pivot.y());
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

TEST(TongueRoll, SidesRiseSymmetricallyMidlineStays) {
  const Case c = head_case(47);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  EXPECT_EQ(rule->kind, RuleKind::rotation);
  EXPECT_EQ(rule->stage, RuleStage::local);
  EXPECT_EQ(rule->axis.cast<double>(), Eigen::Vector3d::UnitZ());
  EXPECT_EQ(rule->intervals(), 2);
  const FaceModel& m = head();
  const MatrixX3d& V0 = m.mesh.V;
  const int left = m.vertex_of({6, 3}), right = m.vertex_of({6, 4}), middle = m.vertex_of({6, 2});
  // 6.3 lies at the axis' height, W from it: it rises by W sin(F AU).
  const double W = (V0.row(left).transpose() - c.pivot).norm();
  for (double F : {512.0, 20000.0, 60000.0}) {
    const MatrixX3d V = applied(*rule, F, V0);
    EXPECT_NEAR(V(left, 1) - V0(left, 1), W * std::sin(F * 1e-5), 1e-5) << "F = " << F;
    EXPECT_NEAR(V(left, 1) - V0(left, 1), V(right, 1) - V0(right, 1), 1e-5);    // the same rise
    EXPECT_NEAR(V(left, 0) - c.pivot.x(), -(V(right, 0) - c.pivot.x()), 1e-5);  // mirrored
    EXPECT_NEAR(turned(V0, V, left, c.pivot), F * 1e-5, 1e-6);
    EXPECT_NEAR(turned(V0, V, right, c.pivot), -F * 1e-5, 1e-6);
    EXPECT_LT((V.row(middle) - V0.row(middle)).norm(), 1e-6);
  }
}

TEST(TongueRoll, AngleGrowsAcrossTheTongue) {
  const Case c = head_case(47);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d& V0 = c.model->mesh.V;
  const double F = 30000, W = std::abs(c.model->feature_point({6, 3})->x() - c.pivot.x());
  const MatrixX3d V = applied(*rule, F, V0);
  int inner = 0;
  for (int v : c.domain) {
    const double dx = V0(v, 0) - c.pivot.x();
    if (std::hypot(dx, V0(v, 1) - c.pivot.y()) < 0.5) continue;
    const double expected = (dx > 0 ? 1 : -1) * std::min(1.0, std::abs(dx) / W) * F * 1e-5;
    ASSERT_NEAR(turned(V0, V, v, c.pivot), expected, 1e-5) << "vertex " << v;
    ASSERT_NEAR(V(v, 2), V0(v, 2), 1e-9);
    if (std::abs(dx) < 0.5 * W) ++inner;
  }
  EXPECT_GT(inner, 10);
}

TEST(TongueRoll, Errors) {
  {
    Case c = head_case(47);
    c.pivot = *c.model->feature_point({6, 3});
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 47 tongue_roll")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "half-width")) << rule.error().message;
  }
  {
    Case c = head_case(47);
    c.pivot.y() = std::numeric_limits<double>::quiet_NaN();
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
  {  // no 6.3
    Mesh mesh = height_field([](double, double) { return 0.0; }, -1, 1, -1, 1, 3, 3);
    FaceModel model = model_of(mesh, {{{6, 1}, 4}});
    Fapu fapu;
    const Case c = model_case(model, 47, {}, Eigen::Vector3d::Zero(), &fapu);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "feature point 6.3")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
