// jaw: 2.1's y drops by exactly F * MNS (within 1e-3 MNS) wherever its circle about the jaw
// axis reaches, and stays at the bottom of the circle beyond; the jaw turns rigidly about the
// x-parallel axis through the pivot; negative values mirror the angle; errors name the cause.
#include <gtest/gtest.h>

#include <cmath>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_jaw();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_jaw()); }

// The angle vertex v turned about the x axis through pivot.
double turned(const MatrixX3d& V0, const MatrixX3d& V, int v, const Eigen::Vector3d& pivot) {
  const Eigen::Vector2d a(V0(v, 1) - pivot.y(), V0(v, 2) - pivot.z()),
      b(V(v, 1) - pivot.y(), V(v, 2) - pivot.z());
  // Positive about +x takes +z toward -y.
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

TEST(Jaw, ChinDropsByExactlyTheValueWhereItsCircleReaches) {
  const Case c = head_case(3);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  EXPECT_EQ(rule->kind, RuleKind::rotation);
  EXPECT_EQ(rule->stage, RuleStage::rigid_parts);
  EXPECT_EQ(rule->axis.cast<double>(), Eigen::Vector3d::UnitX());
  EXPECT_EQ(rule->pivot.cast<double>(), c.pivot);
  const MatrixX3d& V0 = c.model->mesh.V;
  const int chin = c.model->vertex_of({2, 1});
  const double mns = c.fapu.unit(FapuKind::mns);
  const Eigen::Vector2d q(V0(chin, 1) - c.pivot.y(), V0(chin, 2) - c.pivot.z());
  const double reach = (q.x() + q.norm()) / mns;  // the bottom of 2.1's circle
  const double range = fap_info(3).default_range_fapu();
  ASSERT_GT(reach, 500);
  const Rule chin_rule = restricted(*rule, {chin});
  ASSERT_EQ(chin_rule.vertices.size(), 1u);
  int checked = 0;
  for (double F = 0; F <= 1.5 * range; F += 1.3) {
    const MatrixX3d V = applied(chin_rule, F, V0);
    const double target = F < reach ? V0(chin, 1) - F * mns : c.pivot.y() - q.norm();
    ASSERT_NEAR(V(chin, 1), target, 1e-3 * mns)
        << "F = " << F << " (2.1 reaches the bottom at " << reach << ")";
    // z follows the arc: 2.1 stays on its circle about the axis.
    ASSERT_NEAR(std::hypot(V(chin, 1) - c.pivot.y(), V(chin, 2) - c.pivot.z()), q.norm(), 1e-4);
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_LT(rule->intervals(), 4096);  // the accuracy, not the cap, ended the refinement
  std::cout << "[ info ] jaw rule: " << rule->intervals()
            << " intervals; 2.1 reaches the bottom of its circle at F = " << reach << " MNS (default range "
            << range << ")\n";
}

TEST(Jaw, JawTurnsRigidlyAndOpensDownward) {
  const Case c = head_case(3);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d& V0 = c.model->mesh.V;
  const int chin = c.model->vertex_of({2, 1});
  const MatrixX3d V = applied(*rule, 600, V0);
  EXPECT_LT(V(chin, 1), V0(chin, 1) - 5);
  const double angle = turned(V0, V, chin, c.pivot);
  EXPECT_GT(angle, 0.05);
  // Every vertex of the domain (weights of 1) turns by the same angle.
  for (int v : c.domain) {
    if (std::hypot(V0(v, 1) - c.pivot.y(), V0(v, 2) - c.pivot.z()) < 1) continue;
    ASSERT_NEAR(turned(V0, V, v, c.pivot), angle, 1e-6) << "vertex " << v;
    ASSERT_EQ(V(v, 0), V0(v, 0));
  }
}

TEST(Jaw, NegativeValuesRaiseTheChinAlongTheSameArc) {
  const Case c = head_case(3);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d& V0 = c.model->mesh.V;
  const int chin = c.model->vertex_of({2, 1});
  const double mns = c.fapu.unit(FapuKind::mns);
  const Rule chin_rule = restricted(*rule, {chin});
  for (double F = -1.5 * fap_info(3).default_range_fapu(); F < 0; F += 1.1) {
    const MatrixX3d V = applied(chin_rule, F, V0);
    ASSERT_NEAR(V(chin, 1), V0(chin, 1) - F * mns, 1e-3 * mns) << "F = " << F;
    ASSERT_LT(turned(V0, V, chin, c.pivot), 0) << "F = " << F;
  }
}

TEST(Jaw, WeightsScaleTheAngle) {
  Case c = head_case(3);
  for (std::size_t i = 0; i < c.weights.size(); ++i) c.weights[i] = static_cast<float>((i % 4) / 3.0);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d& V0 = c.model->mesh.V;
  const MatrixX3d V = applied(*rule, 800, V0);
  const int chin = c.model->vertex_of({2, 1});
  const double full = turned(V0, applied(*plugin()->generate(head_case(3).input()), 800, V0), chin, c.pivot);
  for (std::size_t i = 0; i < c.domain.size(); i += 11) {
    const int v = c.domain[i];
    if (std::hypot(V0(v, 1) - c.pivot.y(), V0(v, 2) - c.pivot.z()) < 1) continue;
    EXPECT_NEAR(turned(V0, V, v, c.pivot), c.weights[i] * full, 1e-5) << "vertex " << v;
  }
}

TEST(Jaw, HandMadeJaw) {
  // Three points, 2.1 at (0, -30, 40) from a pivot at the origin: rho = 50.
  Mesh mesh;
  mesh.V.resize(3, 3);
  mesh.V << 0, -30, 40, 5, -30, 40, 0, -20, 30;
  mesh.F.resize(1, 3);
  mesh.F << 0, 1, 2;
  FaceModel model = model_of(mesh, {{{2, 1}, 0}});
  Fapu fapu;
  fapu.mns0 = 1024;  // MNS = 1
  const Case c = model_case(model, 3, {}, Eigen::Vector3d::Zero(), &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  for (double F : {1.0, 7.5, 19.0, 20.0}) EXPECT_NEAR(applied(*rule, F, mesh.V)(0, 1), -30 - F, 1e-3) << F;
  // The bottom of the circle is at y = -50: F = 20 reaches it, more stays there.
  for (double F : {20.0, 35.0, 1e4}) EXPECT_NEAR(applied(*rule, F, mesh.V)(0, 1), -50, 1e-3) << F;
  EXPECT_NEAR(applied(*rule, 20, mesh.V)(0, 2), 0, 1e-2);
}

TEST(Jaw, PivotFromParamsOrInput) {
  Case c = head_case(3);
  const Eigen::Vector3d from_params = c.pivot;
  c.pivot = {0, 0, 0};  // params win
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  EXPECT_EQ(rule->pivot.cast<double>(), from_params);
  c.params.clear();
  c.pivot = {0, -20, -70};
  rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  EXPECT_EQ(rule->pivot.cast<double>(), c.pivot);
}

TEST(Jaw, Errors) {
  {
    Case c = head_case(3);
    c.params.erase("pivot_y");
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 3 open_jaw")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "pivot_y is missing")) << rule.error().message;
  }
  {
    Case c = head_case(3);
    c.params["pivot_z"] = 10;  // in front of the chin
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "not in front of the jaw pivot")) << rule.error().message;
  }
  {
    Case c = head_case(3);
    c.params["intervals"] = 0;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "parameter intervals")) << rule.error().message;
  }
  {
    Case c = head_case(3);
    c.fapu.mns0 = -1;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAPU MNS")) << rule.error().message;
  }
  {  // a model without 2.1
    Mesh mesh = height_field([](double, double) { return 0.0; }, 0, 1, 0, 1, 2, 2);
    FaceModel model = model_of(mesh, {});
    Fapu fapu;
    fapu.mns0 = 20;
    const Case c = model_case(model, 3, {}, Eigen::Vector3d(0, 1, -1), &fapu);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "feature point 2.1")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
