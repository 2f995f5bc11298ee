// The calibration block: FDP files (round trip, every error), the calibrator (exact at the
// points sent, on several targets and subsets; affine maps reproduced; rigid parts rigid; pivots
// and FAPU follow), the texture warp (exact, fold-free) and the degenerate FDPs.
#include "fae/calibration/calibration.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "../src/untangle.hpp"  // the untangling, private to the library
#include "fae/calibration/calibration_targets.hpp"
#include "fae/calibration/fdp.hpp"
#include "fae/calibration/texture_calibration.hpp"
#include "fae/core/builtin_plugins.hpp"
#include "fae/core/registry.hpp"
#include "fae/model/head.hpp"
#include "fae/model/quad_head.hpp"
#include "grid.hpp"
#include "testing.hpp"

namespace fae {
namespace {

using testing::has;

const Registry& registry() { return build_plugins(); }

CalibrationOptions options(std::vector<std::string> kernels = {"wu_c4", "wu_c2"}) {
  CalibrationOptions o;
  auto r = use_kernels(o, registry(), kernels);
  EXPECT_TRUE(r) << (r ? "" : r.error().message);
  return o;
}

const FaceModel& head() {
  static const FaceModel m = [] {
    HeadOptions o;
    o.vertices = 2000;
    auto h = build_head(o);
    EXPECT_TRUE(h) << (h ? "" : h.error().message);
    return h ? *h : FaceModel{};
  }();
  return m;
}

const Fdp& target(const std::string& name) {
  static std::map<std::string, Fdp> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  auto t = builtin_calibration_target(name);
  EXPECT_TRUE(t) << (t ? "" : t.error().message);
  return cache[name] = t ? t->fdp : Fdp{};
}

// Largest miss of the points sent, but those the report lists as on a rigid part that cannot
// meet them all.
double max_miss(const FaceModel& calibrated, const Fdp& fdp, const CalibrationReport& report = {}) {
  double worst = 0;
  for (const FdpPoint& p : fdp.points)
    if (std::find(report.inexact.begin(), report.inexact.end(), p.id) == report.inexact.end())
      worst = std::max(worst,
                       (calibrated.mesh.V.row(calibrated.vertex_of(p.id)).transpose() - p.position).norm());
  return worst;
}

// ---- FDP files ----------------------------------------------------------------------------

TEST(Fdp, RoundTripIsExact) {
  Fdp fdp = target("broad");
  fdp.name = "a \"quoted\" name";
  fdp.texture = "face.png";
  const std::string text = format_fdp(fdp);
  auto back = parse_fdp(text, "broad.yaml", "/somewhere");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->name, fdp.name);
  EXPECT_EQ(back->texture, fdp.texture);
  EXPECT_EQ(back->texture_path(), std::filesystem::path("/somewhere/face.png"));
  EXPECT_EQ(back->projection, fdp.projection);
  ASSERT_EQ(back->points.size(), fdp.points.size());
  for (std::size_t i = 0; i < fdp.points.size(); ++i) {
    EXPECT_EQ(back->points[i].id, fdp.points[i].id);
    EXPECT_EQ(back->points[i].position, fdp.points[i].position) << fdp.points[i].id.str();  // bit for bit
    EXPECT_EQ(back->points[i].line, int(i) + 5);
  }
  ASSERT_EQ(back->texture_coordinates.size(), fdp.texture_coordinates.size());
  for (std::size_t i = 0; i < fdp.texture_coordinates.size(); ++i)
    EXPECT_EQ(back->texture_coordinates[i].uv, fdp.texture_coordinates[i].uv);
}

TEST(Fdp, FileRoundTripAndPlanarProjection) {
  testing::TempDir dir;
  Fdp fdp = target("quad");
  EXPECT_EQ(fdp.projection, TextureProjection::planar);
  ASSERT_TRUE(write_fdp(fdp, dir.path() / "q.yaml"));
  auto back = read_fdp(dir.path() / "q.yaml");
  ASSERT_TRUE(back) << back.error().message;
  EXPECT_EQ(back->source, (dir.path() / "q.yaml").string());
  EXPECT_EQ(back->projection, TextureProjection::planar);
  EXPECT_EQ(back->points.size(), 84u);
  auto missing = read_fdp(dir.path() / "nope.yaml");
  ASSERT_FALSE(missing);
  EXPECT_TRUE(has(missing.error().message, "nope.yaml: cannot open")) << missing.error().message;
}

TEST(Fdp, ExtractTakesEveryFeaturePointOfTheModel) {
  const Fdp fdp = extract_fdp(head());
  EXPECT_EQ(fdp.points.size(), 84u);
  for (const FdpPoint& p : fdp.points) EXPECT_EQ(p.position, *head().feature_point(p.id));
  EXPECT_FALSE(fdp.has_texture());
}

struct BadFdp {
  const char* text;
  const char* expect;
};

TEST(Fdp, EveryErrorNamesFileLineAndWhatWasExpected) {
  const BadFdp cases[] = {
      {"fdp: 1\nfeature_points:\n  2.1: [0, 0, 0]\n  12.1: [1, 2, 3]\n",
       "f.yaml:4: '12.1' is not an MPEG-4 feature point (expected a name like 2.1 .. 11.6)"},
      {"feature_points:\n  2.1: [0, .nan, 0]\n",
       "f.yaml:2: feature point 2.1 y: expected a finite number, got '.nan'"},
      {"feature_points:\n  2.1: [0, 0, .inf]\n", "f.yaml:2: feature point 2.1 z: expected a finite number"},
      {"feature_points:\n  2.1: [0, 0, 0]\n  3.5: [1, 1, 1]\n  2.1: [0, 0, 1]\n",
       "f.yaml:4: feature point 2.1 given twice (first on line 2)"},
      {"feature_points:\n  2.1: [0, 0]\n", "f.yaml:2: feature point 2.1: expected [x, y, z]"},
      {"feature_points:\n  2.1: [0, zero, 0]\n",
       "f.yaml:2: feature point 2.1 y: expected a number, got 'zero'"},
      {"feature_points: [1, 2]\n", "f.yaml:1: feature_points: expected a map"},
      {"fdp: 2\nfeature_points: {}\n", "f.yaml:1: fdp: expected format version 1, got 2"},
      {"colour: red\n", "f.yaml:1: unknown key 'colour' (expected fdp, name, feature_points, texture)"},
      {"name: x\n", "no feature_points"},
      {"feature_points:\n  2.1: [0, 0, 0]\ntexture:\n  projection: spherical\n",
       "f.yaml:4: texture projection: expected cylindrical or planar, got 'spherical'"},
      {"feature_points:\n  2.1: [0, 0, 0]\ntexture:\n  coordinates:\n    2.1: [0.5]\n",
       "f.yaml:5: texture coordinates of 2.1: expected [u, v]"},
      {"feature_points:\n  2.1: [0, 0, 0]\ntexture:\n  coordinates:\n    2.1: [0.5, 0.5]\n    2.1: [0.5, "
       "0.6]\n",
       "f.yaml:6: texture coordinates of 2.1 given twice (first on line 5)"},
      {"feature_points:\n  2.1: [0, 0, 0]\ntexture:\n  image: face.png\n", "an image without coordinates"},
      {"feature_points:\n  2.1: [0, 0, 0]\ntexture:\n  scale: 2\n", "f.yaml:4: texture: unknown key 'scale'"},
      {"feature_points: {2.1: [0, 0, 0]\n", "f.yaml:"},
      {"- 1\n- 2\n", "expected a map with feature_points"},
  };
  for (const BadFdp& c : cases) {
    auto r = parse_fdp(c.text, "f.yaml");
    ASSERT_FALSE(r) << c.text;
    EXPECT_TRUE(has(r.error().message, c.expect)) << r.error().message << "\nexpected: " << c.expect;
  }
}

// ---- validation ---------------------------------------------------------------------------

Fdp subset(const Fdp& from, std::initializer_list<const char*> ids) {
  Fdp out;
  out.source = "test.yaml";
  int line = 3;
  for (const char* id : ids) {
    const FdpPoint* p = from.point(*parse_feature_point(id));
    EXPECT_TRUE(p) << id;
    if (p) out.points.push_back({p->id, p->position, line++});
  }
  return out;
}

TEST(Calibration, DegenerateFdpsAreClearErrors) {
  const Fdp t = target("broad");
  auto error_of = [&](const Fdp& fdp, const FaceModel& model = head()) {
    auto r = calibrate(model, fdp, options());
    return r ? std::string("no error") : r.error().message;
  };
  {
    Fdp none;
    none.source = "empty.yaml";
    EXPECT_TRUE(has(error_of(none), "empty.yaml: no feature points to calibrate to")) << error_of(none);
  }
  {
    Fdp f = subset(t, {"2.1", "3.5", "3.6", "9.3"});
    f.points[3].position = f.points[1].position + Eigen::Vector3d(1e-9, 0, 0);
    const std::string e = error_of(f);
    EXPECT_TRUE(has(e, "test.yaml:6: feature points 9.3 and 3.5 (line 4) coincide")) << e;
  }
  {
    Fdp f = subset(t, {"2.1", "3.5", "3.6", "9.3", "11.4", "8.3"});
    for (auto& p : f.points) p.position.z() = 7;
    const std::string e = error_of(f);
    EXPECT_TRUE(has(e, "test.yaml: all 6 feature points lie on one plane while the model's do not")) << e;
  }
  {
    Fdp f = subset(t, {"2.1", "3.5", "3.6", "9.3", "11.4", "8.3"});
    f.points[4].position += Eigen::Vector3d(0, 900, 0);
    const std::string e = error_of(f);
    EXPECT_TRUE(has(e, "test.yaml:7: feature point 11.4 at")) << e;
    EXPECT_TRUE(has(e, "is far outside the head")) << e;
  }
  {
    FaceModel m = head();
    m.feature_vertex[static_cast<std::size_t>(feature_point_slot({9, 3}))] = -1;
    const std::string e = error_of(subset(t, {"2.1", "3.5", "9.3"}), m);
    EXPECT_TRUE(has(e, "test.yaml:5: feature point 9.3: the model")) << e;
    EXPECT_TRUE(has(e, "has no vertex for it")) << e;
  }
  {
    FaceModel m = head();
    m.feature_vertex[static_cast<std::size_t>(feature_point_slot({9, 3}))] = m.vertex_of({2, 1});
    const std::string e = error_of(subset(t, {"2.1", "3.5", "9.3"}), m);
    EXPECT_TRUE(has(e, "feature points 2.1 and 9.3 are one vertex")) << e;
  }
  {
    CalibrationOptions o;
    auto r = calibrate(head(), t, o);
    ASSERT_FALSE(r);
    EXPECT_TRUE(has(r.error().message, "no RBF kernel")) << r.error().message;
    EXPECT_FALSE(use_kernels(o, registry(), std::vector<std::string>{"no_such_kernel"}));
  }
}

// ---- the calibrator ------------------------------------------------------------------------

TEST(Calibration, ExactOnEveryTarget) {
  // Four of the seven here (the conformance suite runs them all): building a target head takes a second.
  for (const std::string name : {"broad", "long_nose", "extreme", "quad"})
    for (const FaceModel* model : {&head()}) {
      const Fdp& t = target(name);
      auto r = calibrate(*model, t, options());
      ASSERT_TRUE(r) << name << ": " << r.error().message;
      const double h = head_height(model->mesh);
      EXPECT_LE(max_miss(r->model, t, r->report), 1e-6 * h) << name;
      EXPECT_LE(r->report.max_miss, 1e-6) << name;
      EXPECT_GT(r->report.levels, 1) << name;
      EXPECT_TRUE(r->model.mesh.V.allFinite());
      EXPECT_EQ(r->model.mesh.F, model->mesh.F);  // same topology
      // FAPU recomputed on the result.
      auto f = r->model.fapu();
      ASSERT_TRUE(f);
      EXPECT_EQ(r->report.fapu_after.es0, f->es0);
      const double es = t.point({3, 5})->position.x() - t.point({3, 6})->position.x();
      EXPECT_NEAR(f->es0, es, 1e-6 * h) << name;
    }
}

TEST(Calibration, TheQuadHeadCalibratesToo) {
  auto quad = quad_head_model();
  ASSERT_TRUE(quad) << quad.error().message;
  for (const char* name : {"broad", "extreme"}) {
    auto r = calibrate(*quad, target(name), options());
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_LE(max_miss(r->model, target(name), r->report), 1e-6 * head_height(quad->mesh));
  }
}

TEST(Calibration, RandomSubsetsFromThreePointsUpAreExact) {
  std::mt19937 rng(5);
  const Fdp& t = target("extreme");
  const double h = head_height(head().mesh);
  for (int size = 3; size <= 84; size += (size < 12 ? 1 : 9)) {
    Fdp sub = t;
    std::shuffle(sub.points.begin(), sub.points.end(), rng);
    sub.points.resize(static_cast<std::size_t>(size));
    sub.texture_coordinates.clear();
    auto r = calibrate(head(), sub, options());
    ASSERT_TRUE(r) << size << ": " << r.error().message;
    EXPECT_LE(max_miss(r->model, sub, r->report), 1e-6 * h) << size;
    if (size == 3) {
      bool noted = false;
      for (const auto& n : r->report.notes) noted |= has(n, "cannot carry an affine map");
      EXPECT_TRUE(noted) << "three points fall back to a translation";
    }
  }
}

TEST(Calibration, SingleLevelAndOtherKernels) {
  const Fdp& t = target("broad");
  const double h = head_height(head().mesh);
  for (const char* k : {"wu_c0", "linear", "thin_plate", "paper_phi33"}) {
    CalibrationOptions o = options({k});
    o.multilevel = false;
    auto r = calibrate(head(), t, o);
    ASSERT_TRUE(r) << k << ": " << r.error().message;
    EXPECT_EQ(r->report.levels, 1) << k;
    EXPECT_LE(max_miss(r->model, t, r->report), 1e-6 * h) << k;
  }
  // A smooth compact kernel on one level spanning the face: an ill-conditioned system, an error
  // that says so (the reason for the multilevel scheme).
  CalibrationOptions o = options({"wu_c4"});
  o.multilevel = false;
  auto r = calibrate(head(), t, o);
  ASSERT_FALSE(r);
  EXPECT_TRUE(has(r.error().message, "ill-conditioned") || has(r.error().message, "singular"))
      << r.error().message;
}

TEST(Calibration, ItsOwnFeaturePointsChangeNothing) {
  auto r = calibrate(head(), extract_fdp(head()), options());
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_LE((r->model.mesh.V - head().mesh.V).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(Calibration, AnAffineMapIsReproducedAwayFromTheEyes) {
  Eigen::Matrix3d a;
  a << 1.1, 0.05, 0, -0.02, 0.95, 0.03, 0, 0.04, 1.2;
  const Eigen::Vector3d b(3, -2, 5);
  Fdp fdp = extract_fdp(head());
  for (auto& p : fdp.points) p.position = a * p.position + b;
  auto r = calibrate(head(), fdp, options());
  ASSERT_TRUE(r) << r.error().message;
  std::vector<char> rigid(static_cast<std::size_t>(head().mesh.V.rows()), 0);
  for (const RigidPart& part : head().rigid_parts)
    for (int v : part.vertices) rigid[static_cast<std::size_t>(v)] = 1;
  // The eyeballs only move (they are not scaled with the map): the lids the map would take into
  // them are cleared (clear_eyeballs), and a face that turned over then is turned back. So the map
  // holds everywhere but near the eyes (within 2 radii of their centres).
  std::vector<std::pair<Eigen::Vector3d, double>> balls;
  for (const char* name : {"eye_l", "eye_r"}) {
    const RigidPart* before = head().rigid_part(name);
    const RigidPart* after = r->model.rigid_part(name);
    ASSERT_TRUE(before && after);
    double radius = 0;
    for (int v : before->vertices)
      radius = std::max(radius, (head().mesh.V.row(v).transpose() - before->pivot).norm());
    balls.emplace_back(after->pivot, radius);
  }
  EXPECT_GT(r->report.cleared, 0);
  double worst = 0;
  int off = 0;
  for (Eigen::Index v = 0; v < head().mesh.V.rows(); ++v) {
    if (rigid[static_cast<std::size_t>(v)]) continue;
    const Eigen::Vector3d p = r->model.mesh.V.row(v).transpose();
    const double miss = (p - (a * head().mesh.V.row(v).transpose() + b)).norm();
    if (std::any_of(balls.begin(), balls.end(),
                    [&](const auto& ball) { return (p - ball.first).norm() < 2 * ball.second; })) {
      off += miss > 1e-9;
      continue;
    }
    worst = std::max(worst, miss);
  }
  EXPECT_LE(worst, 1e-9);
  EXPECT_LE(off, r->report.cleared + r->report.untangled);
}

TEST(Calibration, RigidPartsStayRigidAndTheirPivotsFollow) {
  for (const char* name : {"broad", "extreme", "quad"}) {
    auto r = calibrate(head(), target(name), options());
    ASSERT_TRUE(r) << r.error().message;
    const double h = head_height(head().mesh);
    // Each body: the report's similarity and its own scale, then one translation of its own.
    EXPECT_GT(r->report.similarity.scale, 0.5);
    EXPECT_LT(r->report.similarity.scale, 2.0);
    ASSERT_EQ(r->report.body_maps.size(), head().rigid_parts.size());
    for (std::size_t i = 0; i < head().rigid_parts.size(); ++i) {
      const RigidPart& before = head().rigid_parts[i];
      const RigidPart& after = r->model.rigid_parts[i];
      const Eigen::Matrix3d& sr = r->report.body_maps[i];
      // A similarity: a scale times a rotation.
      const double sc = std::cbrt(sr.determinant());
      EXPECT_LE((sr.transpose() * sr - sc * sc * Eigen::Matrix3d::Identity()).norm(), 1e-9) << name;
      auto placed = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return sr * p; };
      const int a = before.vertices.front();
      const Eigen::Vector3d t = r->model.mesh.V.row(a).transpose() - placed(head().mesh.V.row(a).transpose());
      for (int v : before.vertices)
        EXPECT_LE((r->model.mesh.V.row(v).transpose() - placed(head().mesh.V.row(v).transpose()) - t).norm(),
                  1e-9 * h)
            << name << " " << before.name;
      EXPECT_LE((after.pivot - placed(before.pivot) - t).norm(), 1e-9 * h) << name << " " << before.name;
    }
    // The eyes hold one point each: exact. The bodies of the other built-in targets take the
    // scale and turn of their points (within 8% of the similarity's) and land exactly. The quad
    // head's teeth are taller than the built-in head's by more than that (scaled so, they came
    // through the cheeks), its tongue of another shape: 9.8 and 9.10 (9.9, 9.11), and 6.1 .. 6.4,
    // cannot all land on rigid bodies, and are reported.
    EXPECT_LE(r->report.max_miss, 1e-6);
    if (std::string(name) == "quad") {
      EXPECT_EQ(r->report.inexact.size(), 8u);
      EXPECT_GT(r->report.rigid_max_miss, 1e-6);
      bool noted = false, translated = false;
      for (const auto& n : r->report.notes) {
        noted |= has(n, "rigid part teeth_upper holds feature points 9.8, 9.10");
        translated |=
            has(n, "rigid part teeth_upper: the points it holds (9.8, 9.10) would scale it by 1.09");
      }
      EXPECT_TRUE(noted);
      EXPECT_TRUE(translated);
    } else {
      EXPECT_TRUE(r->report.inexact.empty()) << name;
    }
  }
}

// An FDP in other units, placement and orientation (a person's feature points measured by 0.01 or
// 40 times the model's size, moved, turned by 15 degrees) gives the shape it gives at scale 1, up
// to that similarity, bodies included: the similarity is found first and applied to the whole
// model, the field only reshapes.
TEST(Calibration, AnyScalePlacementAndOrientationGiveTheSameShapeUpToTheSimilarity) {
  const Fdp& base = target("broad");
  auto at_one = calibrate(head(), base, options());
  ASSERT_TRUE(at_one) << at_one.error().message;
  EXPECT_NEAR(at_one->report.similarity.degrees(), 0, 2);
  const double h = head_height(at_one->model.mesh);
  struct Case {
    double scale;
    double degrees;
    Eigen::Vector3d axis, shift;
  };
  for (const Case& c : {Case{0.01, 0, Eigen::Vector3d::UnitY(), {0.2, -0.1, 0.05}},
                        Case{40, 0, Eigen::Vector3d::UnitY(), {-300, 1200, 40}},
                        Case{1, 15, Eigen::Vector3d::UnitY(), {0, 0, 0}},
                        Case{0.01, 15, Eigen::Vector3d(0.3, 1, 0.2).normalized(), {1, 2, 3}},
                        Case{40, 15, Eigen::Vector3d(1, 0, 0), {5, 5, 5}}}) {
    const Eigen::Matrix3d rot =
        Eigen::AngleAxisd(c.degrees * 3.14159265358979323846 / 180, c.axis).toRotationMatrix();
    auto map = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return c.scale * rot * p + c.shift; };
    Fdp fdp = base;
    for (auto& p : fdp.points) p.position = map(p.position);
    auto r = calibrate(head(), fdp, options());
    ASSERT_TRUE(r) << r.error().message;
    const std::string what = fmt::format("scale {} turned {} degrees", c.scale, c.degrees);
    EXPECT_LE(r->report.max_miss, 1e-6) << what;
    EXPECT_NEAR(r->report.similarity.scale, c.scale * at_one->report.similarity.scale, 1e-3 * c.scale)
        << what;
    EXPECT_NEAR(r->report.similarity.degrees(), c.degrees, 2) << what;
    // Every vertex, the bodies' too, where the scale-1 calibration puts it, mapped.
    double worst = 0;
    for (Eigen::Index v = 0; v < head().mesh.V.rows(); ++v)
      worst = std::max(
          worst, (r->model.mesh.V.row(v).transpose() - map(at_one->model.mesh.V.row(v).transpose())).norm() /
                     (c.scale * h));
    EXPECT_LE(worst, 1e-3) << what;
    for (std::size_t i = 0; i < head().rigid_parts.size(); ++i) {
      const RigidPart& body = r->model.rigid_parts[i];
      EXPECT_NEAR(body_radius(r->model.mesh, body),
                  c.scale * body_radius(at_one->model.mesh, at_one->model.rigid_parts[i]), 1e-3 * c.scale * h)
          << what << " " << body.name;
      EXPECT_LE((body.pivot - map(at_one->model.rigid_parts[i].pivot)).norm(), 1e-3 * c.scale * h) << what;
    }
    // FAPU scale with the head (measured along the frame's axes: unturned only).
    if (c.degrees == 0) {
      EXPECT_NEAR(r->report.fapu_after.mw0 / at_one->report.fapu_after.mw0, c.scale, 1e-3 * c.scale) << what;
    }
  }
}

TEST(Calibration, PivotsFollowTheField) {
  // An affine FDP: the field is that affine map everywhere, so the jaw's pivot parameters must be
  // mapped by it exactly. (The bodies' pivots move with their one translation: above.)
  Eigen::Matrix3d a;
  a << 1.05, 0, 0.02, 0, 0.9, 0, -0.03, 0.01, 1.1;
  const Eigen::Vector3d b(-1, 4, 2);
  Fdp fdp = extract_fdp(head());
  for (auto& p : fdp.points) p.position = a * p.position + b;
  auto r = calibrate(head(), fdp, options());
  ASSERT_TRUE(r) << r.error().message;
  const Params& before = head().fap[3].params;
  const Params& after = r->model.fap[3].params;
  ASSERT_TRUE(before.count("pivot_x") && after.count("pivot_x"));
  const Eigen::Vector3d p0(before.at("pivot_x"), before.at("pivot_y"), before.at("pivot_z"));
  const Eigen::Vector3d p1(after.at("pivot_x"), after.at("pivot_y"), after.at("pivot_z"));
  EXPECT_LE((p1 - (a * p0 + b)).norm(), 1e-9);
}

// A skin vertex the warp took into an eyeball goes back out to r + min(its clearance before, r / 10)
// from the ball's centre, in the direction it had from it before the warp; a transmitted feature
// point stays where it is; the ball may have moved (its pivot in the reshaped model).
TEST(Calibration, ClearEyeballsTakesTheSkinBackOutOverTheBall) {
  const FaceModel& model = head();
  const RigidPart* ball = model.rigid_part("eye_l");
  ASSERT_NE(ball, nullptr);
  std::vector<double> d;
  for (int v : ball->vertices) d.push_back((model.mesh.V.row(v).transpose() - ball->pivot).norm());
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  const double r = d[d.size() / 2];
  std::vector<char> body(static_cast<std::size_t>(model.mesh.V.rows()), 0);
  for (const RigidPart& p : model.rigid_parts)
    for (int v : p.vertices) body[static_cast<std::size_t>(v)] = 1;
  // The skin vertices nearest the ball and second nearest (the upper lid's 3.1 aside).
  const int lid_point = model.vertex_of({3, 1});
  std::vector<std::pair<double, int>> near;
  for (Eigen::Index v = 0; v < model.mesh.V.rows(); ++v)
    if (!body[static_cast<std::size_t>(v)] && v != lid_point)
      near.emplace_back((model.mesh.V.row(v).transpose() - ball->pivot).norm() - r, int(v));
  std::sort(near.begin(), near.end());
  ASSERT_GE(near.size(), 2u);
  ASSERT_GE(near[0].first, 0);
  const Eigen::Vector3d shift(0.5, -0.25, 0.75);  // the whole head moves
  FaceModel reshaped = model;
  reshaped.mesh.V.rowwise() += shift.transpose();
  for (RigidPart& p : reshaped.rigid_parts) p.pivot += shift;
  const Eigen::Vector3d centre = ball->pivot + shift;
  auto sink = [&](int v, double depth) {  // to depth * r from the moved centre, off its ray
    const Eigen::Vector3d ray = (model.mesh.V.row(v).transpose() - ball->pivot).normalized();
    reshaped.mesh.V.row(v) =
        (centre + depth * r * (ray + Eigen::Vector3d(0.3, -0.2, 0)).normalized()).transpose();
  };
  const int a = near[0].second, b = near[1].second;
  sink(a, 0.5);
  sink(b, 0.999);
  sink(lid_point, 0.9);
  Fdp fdp;
  fdp.points.push_back({FeaturePointId{3, 1}, model.feature_point({3, 1}).value(), 0});
  const MatrixX3d before = reshaped.mesh.V;
  EXPECT_EQ(clear_eyeballs(model, fdp, reshaped), 2);
  for (const auto& [clearance, v] : {near[0], near[1]}) {
    const Eigen::Vector3d out = reshaped.mesh.V.row(v).transpose() - centre;
    EXPECT_NEAR(out.norm(), r + std::min(clearance, 0.1 * r), 1e-9 * r) << "vertex " << v;
    const Eigen::Vector3d ray = (model.mesh.V.row(v).transpose() - ball->pivot).normalized();
    EXPECT_NEAR(out.normalized().dot(ray), 1, 1e-12) << "vertex " << v;
  }
  EXPECT_EQ(reshaped.mesh.V.row(lid_point), before.row(lid_point));  // transmitted: held
  int changed = 0;
  for (Eigen::Index v = 0; v < before.rows(); ++v) changed += reshaped.mesh.V.row(v) != before.row(v);
  EXPECT_EQ(changed, 2);
}

// ---- texture -----------------------------------------------------------------------------

// A warp that drags one vertex of a grid across its neighbours turns faces over; untangling
// turns them back (moving it back toward its place) and leaves a rigid part where it was.
TEST(Calibration, UntangleUndoesFacesTurnedOver) {
  FaceModel model;
  const int n = 5;
  model.mesh.V.resize(n * n, 3);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) model.mesh.V.row(j * n + i) << i, j, 0;
  model.mesh.F.resize(2 * (n - 1) * (n - 1), 3);
  int f = 0;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      model.mesh.F.row(f++) << a, a + 1, a + n + 1;
      model.mesh.F.row(f++) << a, a + n + 1, a + n;
    }
  RigidPart corner;
  corner.name = "corner";
  corner.rigid = true;
  corner.vertices = {0};
  model.rigid_parts.push_back(corner);
  Mesh reshaped = model.mesh;
  const int centre = 2 * n + 2;
  reshaped.V.row(centre) << 3.6, 2.3, 0;  // past its right-hand neighbour
  reshaped.V.row(0) << 0.1, -0.2, 0;      // the rigid part, moved by the warp: kept
  auto turned = [&](const Mesh& m) {
    int count = 0;
    for (Eigen::Index k = 0; k < m.F.rows(); ++k) {
      auto normal = [&](const MatrixX3d& v) {
        const Eigen::Vector3d a = v.row(m.F(k, 0)), b = v.row(m.F(k, 1)), c = v.row(m.F(k, 2));
        return Eigen::Vector3d((b - a).cross(c - a));
      };
      count += normal(model.mesh.V).dot(normal(m.V)) < 0;
    }
    return count;
  };
  ASSERT_GT(turned(reshaped), 0);
  const Untangled u = untangle(model, Fdp{}, reshaped);
  EXPECT_GT(u.moved, 0);
  EXPECT_EQ(u.turned, 0);
  EXPECT_EQ(turned(reshaped), 0);
  EXPECT_EQ(reshaped.V.row(0), Eigen::RowVector3d(0.1, -0.2, 0));
  EXPECT_LT(reshaped.V(centre, 0), 3.6);
}

namespace {

// n x n vertices at unit spacing in the plane z = 0, two faces a square (fae/testing's grid).
Mesh grid(int n) { return testing::grid(n - 1, n - 1); }

// Doubled areas of the faces of `after`, measured along their normals in `before`.
std::vector<double> facing_areas(const Mesh& before, const MatrixX3d& after) {
  std::vector<double> out;
  for (Eigen::Index f = 0; f < before.F.rows(); ++f) {
    auto cross = [&](const MatrixX3d& v) {
      const Eigen::Vector3d a = v.row(before.F(f, 0)), b = v.row(before.F(f, 1)), c = v.row(before.F(f, 2));
      return Eigen::Vector3d((b - a).cross(c - a));
    };
    out.push_back(cross(before.V).normalized().dot(cross(after)));
  }
  return out;
}

}  // namespace

// One free vertex dragged across its neighbours: it alone moves, to the nearest place where
// every face around it faces as before with a tenth of its area (doubled area 1 here) or more.
TEST(Calibration, UntangleMovesAFreeVertexToTheNearestPlaceThatTurnsItsFacesBack) {
  const Mesh m = grid(5);
  const int centre = 12;
  MatrixX3d after = m.V;
  after.row(centre) << 3.6, 2.3, 0;  // inside the grid: the extent, and so the scale, unchanged
  std::vector<char> held(25, 1), moved(25, 0);
  held[centre] = 0;
  const std::vector<double> dragged = facing_areas(m, after);
  ASSERT_LT(*std::min_element(dragged.begin(), dragged.end()), 0);
  EXPECT_EQ(calibration::untangle_faces(m, after, held, {}, moved), 0);
  const std::vector<double> areas = facing_areas(m, after);
  EXPECT_GE(*std::min_element(areas.begin(), areas.end()), 0.1 - 1e-9);
  EXPECT_NEAR(*std::min_element(areas.begin(), areas.end()), 0.1, 1e-6);  // on the boundary: nearest
  EXPECT_EQ(std::count(moved.begin(), moved.end(), 1), 1);
  EXPECT_TRUE(moved[centre]);
  for (int v = 0; v < 25; ++v) {
    if (v != centre) {
      EXPECT_EQ(after.row(v), m.V.row(v));
    }
  }
}

// In the plane (the texture's use): two free vertices swapped fold their faces; untangling
// unfolds them without leaving the plane and never moves a held vertex.
TEST(Calibration, UntangleUnfoldsInThePlane) {
  const Mesh m = grid(6);
  MatrixX3d after = m.V;
  after.row(14).swap(after.row(15));
  std::vector<char> held(36, 1), moved(36, 0);
  for (int j = 1; j < 5; ++j)
    for (int i = 1; i < 5; ++i) held[static_cast<std::size_t>(j * 6 + i)] = 0;  // the interior is free
  const std::vector<double> folded = facing_areas(m, after);
  ASSERT_LT(*std::min_element(folded.begin(), folded.end()), 0);
  EXPECT_EQ(calibration::untangle_faces(m, after, held, {}, moved), 0);
  const std::vector<double> areas = facing_areas(m, after);
  EXPECT_GT(*std::min_element(areas.begin(), areas.end()), 0);
  EXPECT_EQ(after.col(2).cwiseAbs().maxCoeff(), 0.0);
  for (int v = 0; v < 36; ++v) {
    if (held[static_cast<std::size_t>(v)]) {
      EXPECT_EQ(after.row(v), m.V.row(v)) << v;
    }
  }
}

// Faces not considered (the texture's faces seen edge-on, or across the seam) neither count nor
// constrain.
TEST(Calibration, UntangleLeavesFacesNotConsideredAlone) {
  const Mesh m = grid(3);
  MatrixX3d after = m.V;
  after.row(4) << 2.6, 1.0, 0;  // the centre past its right-hand neighbour
  std::vector<char> held(9, 1), moved(9, 0), none(static_cast<std::size_t>(m.F.rows()), 0);
  held[4] = 0;
  EXPECT_EQ(calibration::untangle_faces(m, after, held, none, moved), 0);
  EXPECT_EQ(after.row(4), Eigen::RowVector3d(2.6, 1.0, 0));
  EXPECT_EQ(std::count(moved.begin(), moved.end(), 1), 0);
}

TEST(TextureCalibration, ExactAndFoldFreeForBothProjections) {
  for (const char* name : {"broad", "long_nose", "extreme", "quad"}) {
    const Fdp& t = target(name);
    auto r = calibrate(head(), t, options());
    ASSERT_TRUE(r) << r.error().message;
    ASSERT_TRUE(r->report.textured);
    ASSERT_TRUE(r->model.mesh.has_uv());
    double miss = 0;
    for (const FdpTexturePoint& p : t.texture_coordinates)
      miss = std::max(miss, (r->model.mesh.UV.row(r->model.vertex_of(p.id)).transpose() - p.uv).norm());
    EXPECT_LE(miss, 1e-9) << name;
    EXPECT_EQ(count_uv_folds(r->model.mesh, t.projection, project_texture(r->model.mesh, t.projection),
                             r->model.mesh.UV),
              0)
        << name;
    EXPECT_EQ(r->report.uv_folds, 0);
    // A cylindrical texture wraps around in u (its seam at the back of the head); a planar one not.
    EXPECT_EQ(r->model.mesh.uv_wraps_u, t.projection == TextureProjection::cylindrical) << name;
  }
}

TEST(TextureCalibration, ProjectionsAreNormalised) {
  Mesh m;
  m.V.resize(4, 3);
  m.V << -1, 0, 0, 1, 2, 0, 0, 1, 1, 0, 1, -1;
  const MatrixX2d cyl = project_texture(m, TextureProjection::cylindrical);
  EXPECT_DOUBLE_EQ(cyl(2, 0), 0.5);   // straight ahead (+z)
  EXPECT_DOUBLE_EQ(cyl(1, 0), 0.75);  // the face's left (+x)
  EXPECT_DOUBLE_EQ(cyl(0, 1), 0.0);
  EXPECT_DOUBLE_EQ(cyl(1, 1), 1.0);
  const MatrixX2d pl = project_texture(m, TextureProjection::planar);
  EXPECT_DOUBLE_EQ(pl(0, 0), 0.0);  // x from -1 .. 1 over the larger side, 2
  EXPECT_DOUBLE_EQ(pl(1, 0), 1.0);
  EXPECT_DOUBLE_EQ(pl(2, 1), 0.5);
}

TEST(TextureCalibration, FoldsAreCounted) {
  Mesh m;
  m.V.resize(3, 3);
  m.V << 0, 0, 1, 1, 0, 1, 0, 1, 1;
  m.F.resize(1, 3);
  m.F << 0, 1, 2;
  MatrixX2d before(3, 2), after(3, 2);
  before << 0, 0, 1, 0, 0, 1;
  after << 0, 0, -1, 0, 0, 1;  // mirrored: turned over
  EXPECT_EQ(count_uv_folds(m, TextureProjection::planar, before, before), 0);
  EXPECT_EQ(count_uv_folds(m, TextureProjection::planar, before, after), 1);
}

TEST(TextureCalibration, PointsOnOneTexturePointAreAnError) {
  Fdp fdp = subset(target("broad"), {"2.1", "3.5", "3.6", "9.3"});
  fdp.projection = TextureProjection::planar;
  // 9.3 and 2.1 both on the midline: give 2.1's texture point a copy of 9.3's position in x, y.
  FaceModel m = head();
  const int v21 = m.vertex_of({2, 1}), v93 = m.vertex_of({9, 3});
  m.mesh.V(v21, 0) = m.mesh.V(v93, 0);
  m.mesh.V(v21, 1) = m.mesh.V(v93, 1);
  fdp.texture_coordinates = {{{2, 1}, {0.5, 0.1}, 8}, {{9, 3}, {0.5, 0.5}, 9}};
  MultilevelRbfOptions o;
  o.kernels = options().kernels;
  auto r = calibrate_texture(m, fdp, o);
  ASSERT_FALSE(r);
  EXPECT_TRUE(has(r.error().message, "test.yaml:9: texture coordinates of 9.3 and 2.1 (line 8)"))
      << r.error().message;
  EXPECT_TRUE(has(r.error().message, "project onto one texture point")) << r.error().message;
}

TEST(CalibrationTargets, AtLeastSixShapesAndTheQuadHead) {
  const auto names = builtin_calibration_target_names();
  EXPECT_GE(names.size(), 7u);
  for (const auto& n : names) EXPECT_FALSE(builtin_calibration_target_description(n).empty()) << n;
  EXPECT_NE(std::find(names.begin(), names.end(), "extreme"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "quad"), names.end());
  const Fdp& broad = target("broad");
  EXPECT_EQ(broad.points.size(), 84u);
  EXPECT_TRUE(broad.has_texture());
  // The shapes differ from the default head.
  EXPECT_GT((broad.point({3, 5})->position - *head().feature_point({3, 5})).norm(), 0.5);
  auto bad = builtin_calibration_target("martian");
  ASSERT_FALSE(bad);
  EXPECT_TRUE(has(bad.error().message, "targets: broad, narrow")) << bad.error().message;
}

}  // namespace
}  // namespace fae
