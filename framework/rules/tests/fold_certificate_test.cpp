// The fold certificate (fae/rules/fold_certificate.hpp) against the plain measurement: rules applied
// with apply_rule_reference and every face's area along its neutral normal computed directly.
#include "fae/rules/fold_certificate.hpp"

#include <gtest/gtest.h>

#include "grid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <random>

#include "fae/rules/sound_mesh.hpp"

namespace fae {
namespace {

using testing::grid;

// The smallest, over the faces, of (area along the neutral normal at F) / (neutral area); for a
// rotation rule, along the neutral normal turned by the face's mean angle.
double least_area_ratio(const Mesh& mesh, const Rule& rule, double F) {
  MatrixX3d P = mesh.V;
  apply_rule_reference(rule, F, P);
  std::vector<double> angle(static_cast<std::size_t>(mesh.V.rows()), 0.0);
  if (rule.kind == RuleKind::rotation) {
    std::vector<double> cov(static_cast<std::size_t>(rule.intervals()));
    interval_coverage(rule, F, cov);
    for (std::size_t i = 0; i < rule.vertices.size(); ++i)
      for (int k = 0; k < rule.intervals(); ++k)
        angle[static_cast<std::size_t>(rule.vertices[i])] +=
            cov[static_cast<std::size_t>(k)] * rule.entry(i, k, 0);
  }
  double least = 1e300;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    auto at = [&](const MatrixX3d& V, int k) -> Eigen::Vector3d { return V.row(mesh.F(f, k)).transpose(); };
    const Eigen::Vector3d c0 = (at(mesh.V, 1) - at(mesh.V, 0)).cross(at(mesh.V, 2) - at(mesh.V, 0));
    double mean = 0;
    for (int k = 0; k < 3; ++k) mean += angle[static_cast<std::size_t>(mesh.F(f, k))] / 3;
    const Eigen::Vector3d n =
        Eigen::AngleAxisd(mean, rule.axis.cast<double>().normalized()) * c0.normalized();
    const double a = n.dot((at(P, 1) - at(P, 0)).cross(at(P, 2) - at(P, 0)));
    least = std::min(least, a / c0.norm());
  }
  return least;
}

// The largest angle, over the faces that bend (their vertices do not all move alike), between a
// face's normal at F and its neutral normal, in degrees.
double most_turn_degrees(const Mesh& mesh, const Rule& rule, double F) {
  MatrixX3d P = mesh.V;
  apply_rule_reference(rule, F, P);
  double most = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    auto at = [&](const MatrixX3d& V, int k) -> Eigen::Vector3d { return V.row(mesh.F(f, k)).transpose(); };
    const Eigen::Vector3d c0 = (at(mesh.V, 1) - at(mesh.V, 0)).cross(at(mesh.V, 2) - at(mesh.V, 0));
    const Eigen::Vector3d c1 = (at(P, 1) - at(P, 0)).cross(at(P, 2) - at(P, 0));
    most =
        std::max(most, std::acos(std::clamp(c0.normalized().dot(c1.normalized()), -1.0, 1.0)) * 180 / M_PI);
  }
  return most;
}

// The area part of the certificate alone (the neighbour test's samples off).
FoldOptions area_only() {
  FoldOptions o;
  o.neighbour_samples = 0;
  return o;
}

// A displacement rule on every vertex: entries per interval drawn at random around `direction`.
Rule random_rule(const Mesh& m, std::vector<float> borders, Eigen::Vector3d direction, double spread,
                 unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  Rule r;
  r.borders = std::move(borders);
  const int K = r.intervals();
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) r.vertices.push_back(static_cast<int>(v));
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    const double w = 0.5 + 0.5 * std::sin(7 * m.V(v, 0) + 3 * m.V(v, 1));  // a smooth weight
    for (int k = 0; k < K; ++k) {
      const Eigen::Vector3d d = w * direction + spread * Eigen::Vector3d(u(rng), u(rng), u(rng));
      for (int c = 0; c < 3; ++c) r.table.push_back(static_cast<float>(d[c] * (1 + 0.3 * k)));
    }
  }
  return r;
}

TEST(FoldCertificate, FirstCrossingIsTheFirstRoot) {
  // 1 - t: reaches 0.2 at 0.8.
  EXPECT_NEAR(first_crossing(1, -1, 0, 0.2, 10), 0.8, 1e-12);
  EXPECT_LT(first_crossing(1, -1, 0, 0.2, 0.5), 0);  // not within the length
  EXPECT_LT(first_crossing(1, 1, 0, 0.2, 10), 0);    // growing
  // 1 - 3t + t^2 = 0.2 at t = (3 - sqrt(9 - 3.2)) / 2.
  EXPECT_NEAR(first_crossing(1, -3, 1, 0.2, 10), (3 - std::sqrt(5.8)) / 2, 1e-12);
  // 1 + t^2 - t never falls to 0.2 (its least is 0.75).
  EXPECT_LT(first_crossing(1, -1, 1, 0.2, 10), 0);
  // 1 + t - t^2: falls to 0.2 past its top, at the positive root.
  EXPECT_NEAR(first_crossing(1, 1, -1, 0.2, 10), (1 + std::sqrt(1 + 3.2)) / 2, 1e-12);
}

TEST(FoldCertificate, LinearFalloffFoldsWhereValueTimesSlopeReachesOneMinusMargin) {
  // Weights fall from 1 at x = 0 to 0 at x = 1; the rule moves along +x by F * 0.01 * w. A face's
  // area ratio is 1 - 0.01 F (the slope is -1), so the margin 0.2 is reached at F = 80.
  const Mesh m = grid(8, 1, 0, 1);
  Rule r;
  r.borders = {-1, 0, 1};
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    r.vertices.push_back(static_cast<int>(v));
    const float w = static_cast<float>(1 - m.V(v, 0));
    for (int k = 0; k < 2; ++k) r.table.insert(r.table.end(), {0.01f * w, 0, 0});
  }
  const FoldCertifier certifier(m);
  const CertifiedRange c = certifier.certify(r, -1000, 1000);
  EXPECT_NEAR(c.high, 80, 1e-3);
  EXPECT_EQ(c.low, -1000);  // stretching the other way folds nothing
  EXPECT_GE(c.face_high, 0);
  EXPECT_EQ(c.face_low, -1);
  EXPECT_NEAR(least_area_ratio(m, r, c.high), 0.2, 1e-6);
}

TEST(FoldCertificate, PiecewiseRulesAgreeWithTheDirectMeasurement) {
  const Mesh m = grid(10, 1, 0.3, 2);
  const FoldCertifier certifier(m);
  int limited = 0;  // sides that end inside the search: the cases that test the root
  for (unsigned seed = 0; seed < 6; ++seed) {
    // Entries of mixed directions: quadratic per interval.
    const Rule r = random_rule(m, {-30, -10, 0, 15, 40}, {0.004, 0.002, 0}, 0.0015, seed);
    const CertifiedRange c = certifier.certify(r, -200, 200, area_only());
    for (int side : {-1, 1}) {
      const double end = side > 0 ? c.high : c.low;
      // Everywhere inside the certified range the faces keep the margin...
      for (int s = 1; s <= 200; ++s) {
        const double F = end * s / 200.0;
        EXPECT_GT(least_area_ratio(m, r, F), 0.2 - 1e-6) << "seed " << seed << " F " << F;
      }
      // ...and where it ends short of the search a face is at the margin.
      if (std::abs(end) < 200) {
        ++limited;
        EXPECT_NEAR(least_area_ratio(m, r, end), 0.2, 1e-5) << "seed " << seed << " side " << side;
        EXPECT_LT(least_area_ratio(m, r, end * 1.01), 0.2) << "seed " << seed << " side " << side;
      }
    }
  }
  EXPECT_GE(limited, 6);
}

TEST(FoldCertificate, ARigidTurnNeverFoldsAndABendingOneIsFoundWhereItFolds) {
  const Mesh m = grid(8, 1, 0.2, 3);
  Rule r;
  r.kind = RuleKind::rotation;
  r.axis = {0, 1, 0};
  r.pivot = {0.5f, 0.5f, -0.3f};
  r.borders = {-1, 0, 1};
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
    r.vertices.push_back(static_cast<int>(v));
    r.table.insert(r.table.end(), {1e-3f, 1e-3f});
  }
  const FoldCertifier certifier(m);
  const CertifiedRange rigid = certifier.certify(r, -3000, 3000, area_only());
  EXPECT_EQ(rigid.low, -3000);
  EXPECT_EQ(rigid.high, 3000);
  // Angles growing with x: the grid bends about the y axis.
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    for (int k = 0; k < 2; ++k)
      r.table[static_cast<std::size_t>(2 * v + k)] = static_cast<float>(1e-3 * m.V(v, 0));
  const CertifiedRange bend = certifier.certify(r, -3000, 3000, area_only());
  EXPECT_TRUE(bend.high < 3000 || bend.low > -3000);
  // Within the range every face keeps the margin and stays within 75 degrees of its neutral
  // normal; just past an end that ends inside the search, one of the two no longer holds.
  for (int side : {-1, 1}) {
    const double end = side > 0 ? bend.high : bend.low;
    for (int s = 1; s <= 100; ++s) {
      EXPECT_GT(least_area_ratio(m, r, end * s / 100.0), 0.2 - 1e-6);
      EXPECT_LT(most_turn_degrees(m, r, end * s / 100.0), 75 + 1e-3);
    }
    if (std::abs(end) < 3000) {
      EXPECT_TRUE(least_area_ratio(m, r, end * 1.02) < 0.2 || most_turn_degrees(m, r, end * 1.02) > 75)
          << "side " << side;
    }
  }
}

// The neighbour test (a face whose normal opposes the sum of its neighbours') is sampled over the
// range the area allows: a flat face whose three neighbours hang below it at a steep angle; their
// outer vertices pushed along the turn about their shared edges (which keeps their own area) turn
// them until their normals' sum opposes the flat face's, long before any face loses its area. The
// certificate ends there, between its samples.
TEST(FoldCertificate, TheNeighbourTestNarrowsWhatTheAreaAllows) {
  Mesh m;
  m.V.resize(6, 3);
  m.V << 0, 0, 0, 1, 0, 0, 0.5, 1, 0, 0.5, -0.3, -0.9, 1.2, 0.8, -0.9, -0.2, 0.8, -0.9;
  m.F.resize(4, 3);
  m.F << 0, 1, 2, 1, 0, 3, 2, 1, 4, 0, 2, 5;
  // Each outer vertex along -(edge direction x its offset from the edge), 1e-3 a FAP unit.
  Rule r;
  r.borders = {-1, 0, 1};
  r.vertices = {3, 4, 5};
  const int edge[3][2] = {{1, 0}, {2, 1}, {0, 2}};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector3d a = m.V.row(edge[i][0]), b = m.V.row(edge[i][1]), o = m.V.row(3 + i);
    const Eigen::Vector3d d = -1e-3 * (b - a).normalized().cross(o - a);
    for (int k = 0; k < 2; ++k) r.table.insert(r.table.end(), {float(d.x()), float(d.y()), float(d.z())});
  }
  const FoldCertifier certifier(m);
  const CertifiedRange area = certifier.certify(r, 0, 3000, area_only());
  const CertifiedRange both = certifier.certify(r, 0, 3000);
  EXPECT_LT(both.high, 0.5 * area.high);
  EXPECT_TRUE(both.neighbour_high);
  EXPECT_FALSE(area.neighbour_high);
  const SoundMesh sound(m);
  const std::vector<int> faces{0, 1, 2, 3};
  auto folds_at = [&](double F) {
    MatrixX3d P = m.V;
    apply_rule_reference(r, F, P);
    return sound.folds(P, faces);
  };
  EXPECT_EQ(folds_at(0.5 * both.high), 0);
  EXPECT_EQ(folds_at(0.999 * both.high), 0);
  EXPECT_GT(folds_at(1.05 * both.high), 0);
}

}  // namespace
}  // namespace fae
