// rotate_weighted_x: the lid feature point moves vertically by exactly F * IRISD, every lid
// vertex keeps its distance to the eyeball centre (so never enters the eyeball), the closed
// upper margin (F = 1024) reaches the lower one, weighted vertices move by w * F * IRISD closing
// and turn by w times the feature point's angle opening, and vertices are held at the top or
// bottom of their circle.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_rotate_weighted_x();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_rotate_weighted_x()); }

double distance(const MatrixX3d& V, int v, const Eigen::Vector3d& p) {
  return (V.row(v).transpose() - p).norm();
}

TEST(RotateWeightedX, LidFeaturePointMovesByExactlyTheValue) {
  for (int fap : {19, 20, 21, 22}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    EXPECT_EQ(rule->kind, RuleKind::rotation);
    EXPECT_EQ(rule->stage, RuleStage::local);
    EXPECT_EQ(rule->axis.cast<double>(), Eigen::Vector3d::UnitX());
    EXPECT_EQ(rule->pivot.cast<double>(), c.pivot);
    const FapInfo& info = fap_info(fap);
    const MatrixX3d& V0 = c.model->mesh.V;
    const int fv = c.model->vertex_of(info.feature_point);
    const Rule fp_rule = restricted(*rule, {fv});
    const double irisd = c.fapu.unit(FapuKind::irisd), r = distance(V0, fv, c.pivot);
    // Where the feature point's circle about the axis lets it go.
    const double qy = V0(fv, 1) - c.pivot.y(), rho = std::hypot(qy, V0(fv, 2) - c.pivot.z());
    const double range = 1.5 * info.default_range_fapu();
    int checked = 0;
    for (double F = -range; F <= range; F += 0.7) {
      const double dy = F * irisd * info.sign();
      if (qy + dy > rho || qy + dy < -rho) continue;
      const MatrixX3d V = applied(fp_rule, F, V0);
      ASSERT_NEAR(V(fv, 1) - V0(fv, 1), dy, 1e-3 * irisd) << "F = " << F;
      ASSERT_NEAR(distance(V, fv, c.pivot), r, 1e-6) << "F = " << F;
      ASSERT_EQ(V(fv, 0), V0(fv, 0));
      ++checked;
    }
    EXPECT_GT(checked, 2000);
    std::cout << "[ info ] FAP " << fap << ": " << rule->intervals() << " intervals\n";
  }
}

TEST(RotateWeightedX, LidsKeepTheirDistanceToTheEyeballCentre) {
  const FaceModel& m = head();
  const Eigen::Vector3d centre = m.rigid_part("eye_l")->pivot;
  double eye_radius = 0;
  for (int v : m.rigid_part("eye_l")->vertices)
    eye_radius = std::max(eye_radius, distance(m.mesh.V, v, centre));
  for (int fap : {19, 21}) {
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    for (double F : {-600.0, 300.0, 1024.0, 1620.0}) {
      const MatrixX3d V = applied(*rule, F, m.mesh.V);
      for (int v : c.domain) {
        const double before = distance(m.mesh.V, v, centre);
        ASSERT_NEAR(distance(V, v, centre), before, 1e-6 * before)
            << "FAP " << fap << " F " << F << " vertex " << v;
        if (before >= eye_radius) {
          ASSERT_GE(distance(V, v, centre), eye_radius - 1e-9);
        }
      }
    }
  }
}

TEST(RotateWeightedX, ClosedUpperMarginReachesTheLower) {
  const FaceModel& m = head();
  const Case c = head_case(19);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d V = applied(*rule, 1024, m.mesh.V);
  const int top = m.vertex_of({3, 1}), bottom = m.vertex_of({3, 3});
  const double irisd = c.fapu.unit(FapuKind::irisd);
  // IRISD0 = 3.1.y - 3.3.y: closing by 1024 IRISD brings 3.1 to the height of 3.3.
  EXPECT_NEAR(V(top, 1), m.mesh.V(bottom, 1), 1e-3 * irisd);
  // Sliding over the eyeball it arrives where the lower margin is (the lids close).
  EXPECT_LT((V.row(top) - m.mesh.V.row(bottom)).norm(), 0.05);
}

// Closing, a vertex of weight w moves its y by w * F * IRISD; opening, it turns by w times the
// feature point's angle (skin near the top or bottom of its circle would otherwise reach it
// early and crowd there).
TEST(RotateWeightedX, WeightedVerticesMoveByTheirShare) {
  Case c = head_case(21);
  for (std::size_t i = 0; i < c.weights.size(); ++i) c.weights[i] = static_cast<float>((i % 3) / 2.0);
  const int fp = c.model->vertex_of({3, 3});
  c.weights[static_cast<std::size_t>(std::find(c.domain.begin(), c.domain.end(), fp) - c.domain.begin())] = 1;
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d& V0 = c.model->mesh.V;
  const double irisd = c.fapu.unit(FapuKind::irisd);
  // A vertex's turn about x through the pivot, from neutral to V.
  auto turn = [&](const MatrixX3d& V, int v) {
    const double a0 = std::atan2(V0(v, 2) - c.pivot.z(), V0(v, 1) - c.pivot.y()),
                 a1 = std::atan2(V(v, 2) - c.pivot.z(), V(v, 1) - c.pivot.y());
    return std::remainder(a1 - a0, 2 * std::numbers::pi);
  };
  int opening = 0, closing = 0;
  // At the borders every vertex is exact (not only the feature point).
  for (float F : rule->borders) {
    const MatrixX3d V = applied(*rule, F, V0);
    const double fp_turn = turn(V, fp);
    for (std::size_t i = 0; i < c.domain.size(); ++i) {
      const int v = c.domain[i];
      if (F > 0) {  // 21 closes the bottom lid upward
        const double qy = V0(v, 1) - c.pivot.y(), rho = std::hypot(qy, V0(v, 2) - c.pivot.z());
        const double target = std::clamp(qy + c.weights[i] * F * irisd, -rho, rho);
        ASSERT_NEAR(V(v, 1) - c.pivot.y(), target, 1e-5) << "F = " << F << " vertex " << v;
      } else {
        ASSERT_NEAR(turn(V, v), c.weights[i] * fp_turn, 1e-5) << "F = " << F << " vertex " << v;
      }
    }
    (F > 0 ? closing : opening) += F != 0;
  }
  EXPECT_GT(closing, 0);
  EXPECT_GT(opening, 0);
}

TEST(RotateWeightedX, HandMadeShellHeldAtTheBottomOfItsCircle) {
  // Points on a shell of radius 10 around the origin, 3.1 at the front top.
  Mesh mesh;
  mesh.V.resize(3, 3);
  mesh.V << 0, 6, 8, 1, 0, 10, 0, -6, -8;  // the last one behind the centre
  mesh.F.resize(1, 3);
  mesh.F << 0, 1, 2;
  FaceModel model = model_of(mesh, {{{3, 1}, 0}});
  Fapu fapu;
  fapu.irisd0 = 1024;  // IRISD = 1
  const Case c = model_case(model, 19, {}, Eigen::Vector3d::Zero(), &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  // Down by 5: y = 1 on the front; the one behind moves down its own circle (z stays negative).
  MatrixX3d V = applied(*rule, 5, mesh.V);
  EXPECT_NEAR(V(0, 1), 1, 1e-3);
  EXPECT_NEAR(V(0, 2), std::sqrt(99.0), 1e-2);
  EXPECT_GE(V(2, 1), -10 - 1e-9);  // -6 - 5 is below its circle: it goes no lower than the bottom
  EXPECT_LT(V(2, 1), -9.9);
  EXPECT_LE(V(2, 2), 1e-6);  // and stays behind the centre (float entries)
  // Down by 30 (beyond the bottom): held at the bottom, y = -10.
  V = applied(*rule, 30, mesh.V);
  EXPECT_NEAR(V(0, 1), -10, 1e-3);
  EXPECT_NEAR(V(1, 1), -std::hypot(0.0, 10.0), 1e-3);
  for (int v = 0; v < 3; ++v) EXPECT_NEAR(V.row(v).norm(), mesh.V.row(v).norm(), 1e-6);
}

TEST(RotateWeightedX, Errors) {
  {
    const Case c = head_case(23);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 23 yaw_l_eyeball")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "not a vertical move")) << rule.error().message;
  }
  {
    Case c = head_case(19);
    c.pivot.z() = std::numeric_limits<double>::infinity();
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
  {
    Case c = head_case(19);
    c.fapu.irisd0 = 0;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAPU IRISD")) << rule.error().message;
  }
  {  // the model lacks 3.1
    Mesh mesh = height_field([](double, double) { return 1.0; }, 0, 1, 0, 1, 2, 2);
    FaceModel model = model_of(mesh, {});
    Fapu fapu;
    fapu.irisd0 = 10;
    const Case c = model_case(model, 19, {}, Eigen::Vector3d::Zero(), &fapu);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "feature point 3.1")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
