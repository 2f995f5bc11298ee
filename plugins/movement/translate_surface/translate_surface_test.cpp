// translate_surface: the feature point's x (or y) moves by exactly F * FAPU while it stays near
// the neutral surface (where plain translate_axis leaves the skull), weighted vertices move by
// their share over their own part of the surface, other vertices stay; errors name the cause.
#include <gtest/gtest.h>

#include <cmath>

#include "movement_testing.hpp"

namespace fae {
const PluginDescriptor& builtin_descriptor_translate_surface();
const PluginDescriptor& builtin_descriptor_translate_axis();

namespace {

using namespace movement_testing;

std::unique_ptr<Movement> plugin() { return make(builtin_descriptor_translate_surface()); }

const std::vector<int>& skin_faces() {
  static const std::vector<int> faces =
      faces_of_parts(head().mesh, {"skin", "eyebrow_l", "eyebrow_r", "scalp"});
  return faces;
}

TEST(TranslateSurface, FeaturePointMovesByExactlyTheValue) {
  for (int fap : {31, 32, 33, 34, 35, 36, 37, 38, 41, 42}) {
    SCOPED_TRACE("FAP " + std::to_string(fap));
    const Case c = head_case(fap);
    auto rule = plugin()->generate(c.input());
    ASSERT_TRUE(rule) << rule.error().message;
    EXPECT_EQ(rule->kind, RuleKind::displacement);
    EXPECT_EQ(rule->stage, RuleStage::local);
    EXPECT_NE(std::find(rule->borders.begin(), rule->borders.end(), 0.0f), rule->borders.end());
    const FapInfo& info = fap_info(fap);
    const int fv = c.model->vertex_of(info.feature_point), axis = info.axis();
    const double unit = c.fapu.unit(info.unit);
    const Rule fp = restricted(*rule, {fv});
    for (double F = -1.5 * info.default_range_fapu(); F <= 1.5 * info.default_range_fapu(); F += 7.3) {
      const MatrixX3d V = applied(fp, F, c.model->mesh.V);
      ASSERT_NEAR(V(fv, axis) - c.model->mesh.V(fv, axis), F * unit * info.sign(), 1e-3 * unit)
          << "F = " << F;
      ASSERT_EQ(V(fv, 1 - axis), c.model->mesh.V(fv, 1 - axis));
    }
    std::cout << "[ info ] FAP " << fap << ": " << rule->intervals() << " intervals\n";
  }
}

// Raising a brow by 300 ENS (about 14 mm on the head) moves it back over the forehead: it stays
// within 0.6 mm of the neutral skin where translate_axis ends 4 mm or more in front of it (the
// cheeks, flatter: 0.5 mm at 400 MNS; a squeeze toward the midline, over the flat of the brow's
// inner end: 0.2 mm at 300 ES), and at least twice as close as translate_axis. The values
// that take a point toward an eye (a brow lowered, a squeeze outward, a cheek lifted) move it
// straight instead: exactly as translate_axis does.
TEST(TranslateSurface, FeaturePointSlidesOverTheSkull) {
  const FaceModel& m = head();
  auto axis_plugin = make(builtin_descriptor_translate_axis());
  struct Check {
    int fap;
    std::vector<double> values;
    double axis_leaves;  // translate_axis is at least this far off at the largest |F| it slides at
  };
  const Check checks[] = {{31, {-300, -150, 150, 300}, 4.0}, {32, {-300, 150, 300}, 4.0},
                          {33, {-200, 100, 300}, 4.0},       {34, {-200, 100, 300}, 4.0},
                          {35, {-300, 150, 300}, 4.0},       {36, {-300, 300}, 4.0},
                          {37, {-300, -150, 150, 300}, 0.2}, {38, {-300, 150}, 0.2},
                          {41, {100, 200, 400}, 0.5},        {42, {100, 200, 400}, 0.5}};
  int straight_sides = 0;
  for (const Check& k : checks) {
    SCOPED_TRACE("FAP " + std::to_string(k.fap));
    const Case c = head_case(k.fap);
    auto surface = plugin()->generate(c.input());
    auto straight = axis_plugin->generate(c.input());
    ASSERT_TRUE(surface && straight);
    const FapInfo& info = fap_info(k.fap);
    const int fv = m.vertex_of(info.feature_point);
    const Eigen::Vector3d p = m.mesh.V.row(fv).transpose();
    const Rule s1 = restricted(*surface, {fv}), a1 = restricted(*straight, {fv});
    double widest = 0, axis_off = 0, surface_off = 0;
    for (double F : k.values) {
      const Eigen::Vector3d on_surface = applied(s1, F, m.mesh.V).row(fv).transpose(),
                            on_axis = applied(a1, F, m.mesh.V).row(fv).transpose();
      if (heads_toward_eye(m, p, info.axis(), F * info.sign())) {
        ++straight_sides;
        EXPECT_LT((on_surface - on_axis).norm(), 1e-9) << "F = " << F << " moves straight";
        continue;
      }
      const double ds = distance_to_surface(m.mesh, on_surface, skin_faces());
      const double da = distance_to_surface(m.mesh, on_axis, skin_faces());
      EXPECT_LT(ds, 0.6) << "F = " << F << " (translate_axis: " << da << ")";
      if (std::abs(F) >= widest) {
        widest = std::abs(F);
        axis_off = std::max(axis_off, da);
        surface_off = std::max(surface_off, ds);
      }
    }
    EXPECT_GT(axis_off, k.axis_leaves);
    EXPECT_LT(surface_off, 0.5 * axis_off);  // at least twice as close as the straight move
  }
  EXPECT_GE(straight_sides, 8);  // the brows' lowering at least
}

// Which way is toward an eye: a point beside and above the left eye heads toward it going down
// and outward (toward the ball's centre), not going up or toward the midline; a point far from
// both eyes heads toward neither; a head without eyeballs has none to head toward.
TEST(TranslateSurface, HeadsTowardEyeOnlyNearAnEyeAndTowardItsCentre) {
  const FaceModel& m = head();
  const RigidPart* eye = m.rigid_part("eye_l");
  ASSERT_NE(eye, nullptr);
  const double r = body_radius(m.mesh, *eye);
  const double side = eye->pivot.x() > 0 ? 1 : -1;  // the left eye's side of the midline
  const Eigen::Vector3d above = eye->pivot + Eigen::Vector3d(-side * 0.8 * r, 1.2 * r, r);
  EXPECT_TRUE(heads_toward_eye(m, above, 1, -1));      // down
  EXPECT_FALSE(heads_toward_eye(m, above, 1, +1));     // up
  EXPECT_TRUE(heads_toward_eye(m, above, 0, side));    // outward, toward the ball's centre
  EXPECT_FALSE(heads_toward_eye(m, above, 0, -side));  // toward the midline
  const Eigen::Vector3d far = eye->pivot + Eigen::Vector3d(0, 3 * r, 0);
  EXPECT_FALSE(heads_toward_eye(m, far, 1, -1));
  FaceModel no_eyes = m;
  no_eyes.rigid_parts.clear();
  EXPECT_FALSE(heads_toward_eye(no_eyes, above, 1, -1));
}

// Lowered 300 ENS, the inner brow does not follow the orbit's wall into the socket: its z stays.
TEST(TranslateSurface, ALoweredBrowDoesNotDiveIntoTheSocket) {
  const FaceModel& m = head();
  const Case c = head_case(31);
  auto surface = plugin()->generate(c.input());
  ASSERT_TRUE(surface) << surface.error().message;
  const int fv = m.vertex_of(fap_info(31).feature_point);
  const Rule s1 = restricted(*surface, {fv});
  for (double F : {-100.0, -200.0, -300.0})
    EXPECT_EQ(applied(s1, F, m.mesh.V)(fv, 2), m.mesh.V(fv, 2)) << "F = " << F;
  EXPECT_LT(applied(s1, 300, m.mesh.V)(fv, 2), m.mesh.V(fv, 2) - 4);  // raised, it slides back
}

// The skin around the feature point moves parallel to it: each vertex by its weight times the
// feature point's displacement (but where the eyeballs lift it: not in this domain's part above
// them, so every vertex is checked against the law or against the ball it is lifted onto).
TEST(TranslateSurface, DomainMovesParallelToTheFeaturePoint) {
  const FaceModel& m = head();
  const Case c = head_case(35);
  auto surface = plugin()->generate(c.input());
  ASSERT_TRUE(surface) << surface.error().message;
  const int fv = m.vertex_of(fap_info(35).feature_point);
  for (double F : {-150.0, 200.0}) {
    const MatrixX3d V = applied(*surface, F, m.mesh.V);
    const Eigen::Vector3d d = (V.row(fv) - m.mesh.V.row(fv)).transpose();
    for (std::size_t i = 0; i < c.domain.size(); ++i) {
      const int v = c.domain[i];
      const Eigen::Vector3d got = (V.row(v) - m.mesh.V.row(v)).transpose();
      const Eigen::Vector3d want = double(c.weights[i]) * d;
      EXPECT_NEAR(got.x(), want.x(), 1e-9) << "vertex " << v << " F = " << F;
      EXPECT_NEAR(got.y(), want.y(), 1e-9) << "vertex " << v << " F = " << F;
      EXPECT_GE(got.z(), want.z() - 1e-9) << "vertex " << v << " F = " << F;  // lifted, never sunk
    }
  }
}

TEST(TranslateSurface, WeightsAndOtherVertices) {
  Case c = head_case(31);
  const MatrixX3d& V0 = c.model->mesh.V;
  for (std::size_t i = 0; i < c.weights.size(); ++i) c.weights[i] = static_cast<float>((i % 3) / 2.0);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  const double F = 240, unit = c.fapu.unit(FapuKind::ens);
  const MatrixX3d V = applied(*rule, F, V0);
  std::vector<char> in(static_cast<std::size_t>(V0.rows()), 0);
  for (std::size_t i = 0; i < c.domain.size(); ++i) {
    const int v = c.domain[i];
    in[static_cast<std::size_t>(v)] = 1;
    EXPECT_NEAR(V(v, 1) - V0(v, 1), c.weights[i] * F * unit, 1e-3 * unit) << "vertex " << v;
    EXPECT_EQ(V(v, 0), V0(v, 0));
    if (c.weights[i] == 0) {
      EXPECT_EQ(V.row(v), V0.row(v));
    }
  }
  for (Eigen::Index v = 0; v < V0.rows(); ++v) {
    if (!in[static_cast<std::size_t>(v)]) {
      ASSERT_EQ(V.row(v), V0.row(v)) << "vertex " << v;
    }
  }
}

TEST(TranslateSurface, HandMadeDomeCarriesItsPatchAlongThePointsPath) {
  // A dome z = sqrt(R^2 - x^2 - y^2) - R, R = 60, on a 2 mm grid; the domain is a patch near the
  // middle, 4.1 at its centre, all of weight 1; ENS0 = 48 mm as on a face. Moved 10 mm up or down,
  // 4.1 stays on the dome and the patch moves with it as one.
  const double R = 60;
  auto dome = [R](double x, double y) { return std::sqrt(R * R - x * x - y * y) - R; };
  Mesh mesh = height_field(dome, -40, 40, -40, 40, 41, 41);
  const int centre = 20 * 41 + 20;  // (0, 0)
  std::vector<int> domain;
  for (int j = 16; j <= 24; ++j)
    for (int i = 16; i <= 24; ++i) domain.push_back(j * 41 + i);
  FaceModel model = model_of(mesh, {{{4, 1}, centre}});
  Fapu fapu;
  fapu.ens0 = 48;
  const double ens = 48.0 / 1024;
  const Case c = model_case(model, 31, domain, Eigen::Vector3d::Zero(), &fapu);
  auto rule = plugin()->generate(c.input());
  ASSERT_TRUE(rule) << rule.error().message;
  for (double F : {-10 / ens, 4 / ens, 10 / ens}) {
    const MatrixX3d V = applied(*rule, F, mesh.V);
    // Within the tabulation's default tolerance (2 FAPU) plus the chordal sag of the grid
    // (<= 0.01 mm over 2 mm cells) and the smoothing.
    ASSERT_NEAR(V(centre, 2), dome(V(centre, 0), V(centre, 1)), 2 * ens + 0.015) << "F = " << F;
    const Eigen::RowVector3d d = V.row(centre) - mesh.V.row(centre);
    for (int v : domain) {
      EXPECT_NEAR(V(v, 1), mesh.V(v, 1) + F * ens, 1e-5);
      ASSERT_LT((V.row(v) - mesh.V.row(v) - d).norm(), 1e-9) << "vertex " << v << " F = " << F;
    }
  }
}

TEST(TranslateSurface, Errors) {
  {
    const Case c = head_case(16);  // push_b_lip: forward, along z
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAP 16 push_b_lip")) << rule.error().message;
    EXPECT_TRUE(has(rule.error().message, "needs a FAP along x or y")) << rule.error().message;
  }
  {
    Case c = head_case(31);
    c.params["smoothing"] = -1;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "parameter smoothing")) << rule.error().message;
  }
  {
    Case c = head_case(31);
    c.fapu.ens0 = 0;
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "FAPU ENS")) << rule.error().message;
  }
  {
    Case c = head_case(41);
    c.domain.pop_back();
    auto rule = plugin()->generate(c.input());
    ASSERT_FALSE(rule);
    EXPECT_TRUE(has(rule.error().message, "weights")) << rule.error().message;
  }
}

}  // namespace
}  // namespace fae
