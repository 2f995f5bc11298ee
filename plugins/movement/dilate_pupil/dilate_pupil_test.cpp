// dilate_pupil: the pupil ring's radius grows by F * IRISD / 2, the pupil centre 3.5 and the
// iris edge stay, the profile falls linearly across the iris, and every vertex moves tangent
// to the eyeball.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_dilate_pupil();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_dilate_pupil()); }

// An eyeball cap of radius 12 about (0, 0, -12): the pole (3.5) at the origin and rings of 12
// vertices at the distances from the axis given.
Mesh eye_cap(const std::vector<double>& radii) {
  Mesh m;
  m.V.resize(1 + 12 * static_cast<Eigen::Index>(radii.size()), 3);
  m.V.row(0) << 0, 0, 0;
  Eigen::Index k = 1;
  for (double r : radii)
    for (int s = 0; s < 12; ++s) {
      const double az = 2 * std::numbers::pi * s / 12;
      m.V.row(k++) << r * std::cos(az), r * std::sin(az), std::sqrt(144 - r * r) - 12;
    }
  return m;
}

double axis_distance(const MatrixX3d& V, int v, const Eigen::Vector3d& centre) {
  // The axis is z through the centre in eye_cap, and (x, y) = 3.5's on the head.
  return std::hypot(V(v, 0) - centre.x(), V(v, 1) - centre.y());
}

TEST(DilatePupil, HandMadeEyeProfile) {
  const std::vector<double> radii = {1, 2, 4, 6, 8};
  FaceModel model = model_of(eye_cap(radii), {{{3, 5}, 0}});
  Fapu fapu;
  fapu.irisd0 = 12;  // R_p = 2, R_i = 6
  const Eigen::Vector3d centre(0, 0, -12);
  const Case c = model_case(model, 29, {}, centre, &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  EXPECT_EQ(rule->kind, RuleKind::displacement);
  EXPECT_EQ(rule->stage, RuleStage::local);
  EXPECT_EQ(rule->intervals(), 2);
  const double irisd = 12.0 / 1024;
  const double expected_g[] = {0.5, 1, 0.5, 0, 0};
  for (double F : {-300.0, 50.0, 420.0}) {
    const MatrixX3d V = applied(*rule, F, model.mesh.V);
    EXPECT_EQ(V.row(0), model.mesh.V.row(0));  // 3.5 stays
    for (std::size_t ring = 0; ring < radii.size(); ++ring)
      for (int s = 0; s < 12; ++s) {
        const int v = 1 + static_cast<int>(ring) * 12 + s;
        const double grown = std::hypot(V(v, 0), V(v, 1)) - radii[ring];
        EXPECT_NEAR(grown, F * irisd / 2 * expected_g[ring], 1e-6)
            << "ring r = " << radii[ring] << " F = " << F;
        // Tangent to the eyeball at the vertex.
        const Eigen::Vector3d q = model.mesh.V.row(v).transpose() - centre;
        const Eigen::Vector3d d = (V.row(v) - model.mesh.V.row(v)).transpose();
        EXPECT_NEAR(d.dot(q), 0, 1e-5 * q.norm() * (d.norm() + 1e-9));
      }
  }
}

TEST(DilatePupil, HeadPupilRingGrows) {
  const FaceModel& m = head();
  for (int fap : {29, 30}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    Case c = head_case(fap);
    const char* pupil_part = fap == 29 ? "pupil_l" : "pupil_r";
    const char* iris_part = fap == 29 ? "iris_l" : "iris_r";
    // The ring: vertices both of the pupil's faces and of the iris's.
    std::vector<char> in_pupil(static_cast<std::size_t>(m.mesh.V.rows()), 0);
    for (int f : faces_of_parts(m.mesh, {pupil_part}))
      for (int k = 0; k < 3; ++k) in_pupil[static_cast<std::size_t>(m.mesh.F(f, k))] = 1;
    std::vector<int> ring;
    for (int f : faces_of_parts(m.mesh, {iris_part}))
      for (int k = 0; k < 3; ++k) {
        const int v = m.mesh.F(f, k);
        if (in_pupil[static_cast<std::size_t>(v)] && std::find(ring.begin(), ring.end(), v) == ring.end())
          ring.push_back(v);
      }
    ASSERT_GE(ring.size(), 8u);
    const Eigen::Vector3d centre = c.feature_point;
    double ring_radius = 0;
    for (int v : ring) ring_radius += axis_distance(m.mesh.V, v, centre) / double(ring.size());
    const double irisd = c.fapu.unit(FapuKind::irisd), irisd0 = 1024 * irisd;
    const int pupil_centre = m.vertex_of(fap_info(fap).feature_point);

    // The model's ring lies near IRISD0 / 6; with pupil_radius set to it, it grows by exactly m.
    EXPECT_NEAR(ring_radius, irisd0 / 6, 0.05 * irisd0 / 6);
    for (bool measured : {false, true}) {
      if (measured) c.params["pupil_radius"] = ring_radius;
      auto rule = plugin()->generate(c.input());
      ASSERT_TRUE(rule) << rule.error().message;
      const double share = measured ? 1.0 : ring_radius / (irisd0 / 6);
      for (double F : {-120.0, 200.0, 420.0}) {
        const MatrixX3d V = applied(*rule, F, m.mesh.V);
        for (int v : ring)
          ASSERT_NEAR(axis_distance(V, v, centre) - axis_distance(m.mesh.V, v, centre), F * irisd / 2 * share,
                      1e-3 * irisd)
              << "vertex " << v << " F = " << F;
        EXPECT_EQ(V.row(pupil_centre), m.mesh.V.row(pupil_centre));
        for (int v : c.domain) {  // tangent to the eyeball
          const Eigen::Vector3d q = m.mesh.V.row(v).transpose() - c.pivot;
          const Eigen::Vector3d d = (V.row(v) - m.mesh.V.row(v)).transpose();
          ASSERT_LE(std::abs(d.dot(q)), 1e-5 * q.norm() * (d.norm() + 1e-9)) << "vertex " << v;
        }
      }
    }
  }
}

TEST(DilatePupil, WeightsOnlyWhenAsked) {
  Case c = head_case(29);
  for (float& w : c.weights) w = 0.5f;
  auto plain = plugin()->generate(c.input());
  ASSERT_TRUE(plain) << plain.error().message;
  c.params["weighted"] = 1;
  auto weighted = plugin()->generate(c.input());
  ASSERT_TRUE(weighted) << weighted.error().message;
  ASSERT_EQ(plain->table.size(), weighted->table.size());
  for (std::size_t j = 0; j < plain->table.size(); ++j)
    EXPECT_FLOAT_EQ(weighted->table[j], 0.5f * plain->table[j]);
  double moved = 0;
  for (float t : plain->table) moved += std::abs(t);
  EXPECT_GT(moved, 0);
}

TEST(DilatePupil, Errors) {
  {
    Case c = head_case(29);
    c.params["pupil_radius"] = 7;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 29 dilate_l_pupil")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "must exceed pupil_radius")) << rule.error().message;
  }
  {
    Case c = head_case(29);
    c.pivot = c.feature_point;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "no pupil axis")) << rule.error().message;
  }
  {
    Case c = head_case(29);
    c.params["weighted"] = 0.5;
    EXPECT_FALSE(plugin()->generate(c.input()));
  }
  {
    Case c = head_case(30);
    c.fapu.irisd0 = std::numeric_limits<double>::quiet_NaN();
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAPU IRISD")) << rule.error().message;
  }
  {  // no 3.5
    FaceModel model = model_of(eye_cap({1, 2}), {});
    Fapu fapu;
    fapu.irisd0 = 12;
    const Case c = model_case(model, 29, {}, Eigen::Vector3d(0, 0, -12), &fapu);
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "feature point 3.5")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
