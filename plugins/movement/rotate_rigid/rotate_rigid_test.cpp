// rotate_rigid: an eyeball turns by exactly F * 1e-5 rad about its centre, rigidly, in the
// standard's directions; the head turns about 7.1; weights scale each vertex's angle.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_rotate_rigid();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_rotate_rigid()); }

double angle_between(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

TEST(RotateRigid, EyeballTurnsByExactlyTheAngleAboutItsCentre) {
  for (int fap : {23, 24, 25, 26}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    EXPECT_EQ(rule->kind, RuleKind::rotation);
    EXPECT_EQ(rule->stage, RuleStage::rigid_parts);
    EXPECT_EQ(rule->intervals(), 2);
    const FapInfo& info = fap_info(fap);
    EXPECT_EQ(rule->axis.cast<double>(), Eigen::Vector3d::Unit(info.axis()));
    const MatrixX3d& V0 = c.model->mesh.V;
    const Eigen::Vector3d centre = c.pivot;
    const int pupil = c.model->vertex_of(info.feature_point);
    for (double F : {-1000.0, 1.0, 500.0, 20000.0, -153600.0}) {
      const MatrixX3d V = applied(*rule, F, V0);
      const Eigen::Vector3d before = V0.row(pupil).transpose() - centre;
      const Eigen::Vector3d after = V.row(pupil).transpose() - centre;
      EXPECT_NEAR(angle_between(before, after), std::abs(F) * 1e-5, 1e-6) << "F = " << F;
      // Positive yaw turns the gaze to the face's left (+x), positive pitch down (-y).
      const double toward = info.axis() == 1 ? after.x() - before.x() : before.y() - after.y();
      EXPECT_GT(F * toward, 0) << "F = " << F;
      // Rigid about the fixed centre: distances to it and between vertices are kept.
      for (std::size_t i = 0; i < c.domain.size(); ++i) {
        const int v = c.domain[i], u = c.domain[(i * 7 + 3) % c.domain.size()];
        ASSERT_NEAR((V.row(v).transpose() - centre).norm(), (V0.row(v).transpose() - centre).norm(), 1e-5);
        ASSERT_NEAR((V.row(v) - V.row(u)).norm(), (V0.row(v) - V0.row(u)).norm(), 1e-5);
      }
    }
  }
}

TEST(RotateRigid, HeadTurnsAboutTheTopOfTheSpine) {
  const FaceModel& m = head();
  const Eigen::Vector3d nose = *m.feature_point({9, 3}), top = *m.feature_point({11, 1});
  for (int fap : {48, 49, 50}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    EXPECT_EQ(rule->stage, RuleStage::head);
    EXPECT_EQ(rule->pivot.cast<double>(), *m.feature_point({7, 1}));
    const double F = 30000;  // 0.3 rad
    const MatrixX3d V = applied(*rule, F, m.mesh.V);
    const Eigen::Vector3d n = V.row(m.vertex_of({9, 3})).transpose() - nose;
    const Eigen::Vector3d t = V.row(m.vertex_of({11, 1})).transpose() - top;
    // Pitch: the nose goes down; yaw: to the face's left; roll: the top toward the face's right.
    const double moved = fap == 48 ? -n.y() : fap == 49 ? n.x() : -t.x();
    EXPECT_GT(moved, 1);
    const int spine = m.vertex_of({7, 1});
    EXPECT_LT((V.row(spine) - m.mesh.V.row(spine)).norm(), 1e-5);
  }
}

TEST(RotateRigid, WeightsScaleEachVertexAngle) {
  // The head yaw with a fall-off down the neck: w = 1 above y = -60, 0 below y = -160.
  Case c = head_case(49);
  const MatrixX3d& V0 = c.model->mesh.V;
  for (std::size_t i = 0; i < c.domain.size(); ++i)
    c.weights[i] = static_cast<float>(std::clamp((V0(c.domain[i], 1) + 160) / 100, 0.0, 1.0));
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const double F = -40000;
  const MatrixX3d V = applied(*rule, F, V0);
  for (std::size_t i = 0; i < c.domain.size(); i += 37) {
    const int v = c.domain[i];
    Eigen::Vector3d a = V0.row(v).transpose() - c.pivot, b = V.row(v).transpose() - c.pivot;
    a.y() = b.y() = 0;  // about the y axis
    if (a.norm() < 5) continue;
    const double turned = std::atan2(a.cross(b).y(), a.dot(b));
    EXPECT_NEAR(turned, c.weights[i] * F * 1e-5, 1e-6) << "vertex " << v;
  }
}

TEST(RotateRigid, HandMadeSphere) {
  // A sphere about (1, 2, 3) as an eyeball: FAP 25 pitch with the pole as 3.5.
  const Eigen::Vector3d centre(1, 2, 3);
  FaceModel model = model_of(sphere(centre, 2, 8, 12), {{{3, 5}, 0}});
  Fapu fapu;
  const Case c = model_case(model, 25, {}, centre, &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const MatrixX3d V = applied(*rule, 50000, model.mesh.V);  // 0.5 rad down
  EXPECT_NEAR(V(0, 1), centre.y() - 2 * std::sin(0.5), 1e-6);
  EXPECT_NEAR(V(0, 2), centre.z() + 2 * std::cos(0.5), 1e-6);
}

TEST(RotateRigid, Errors) {
  {
    const Case c = head_case(47);  // tongue roll: not about an axis
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 47 tongue_roll")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "not a rotation about an axis")) << rule.error().message;
  }
  {
    const Case c = head_case(4);  // a translation
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
  {
    Case c = head_case(23);
    c.pivot.x() = std::numeric_limits<double>::quiet_NaN();
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "pivot")) << rule.error().message;
  }
  {
    Case c = head_case(23);
    c.domain.push_back(c.model->mesh.V.rows());
    c.weights.push_back(1);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "not in the mesh")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
