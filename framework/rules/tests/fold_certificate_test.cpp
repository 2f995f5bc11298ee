// The fold certificate (fae/rules/fold_certificate.hpp) against the plain measurement: rules applied
// with apply_rule_reference and every face's area along its neutral normal computed directly.
#include "fae/rules/fold_certificate.hpp"

#include <gtest/gtest.h>

#include "grid.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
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

// The bounds that spare the certificate's sampling (fold_certificate.hpp, TurnAngles) hold for a
// turn's every value: a rule turning each vertex of a jittered grid by its own random angle per
// interval about a slanted axis, and a separable one (a scale per vertex times a profile), posed at
// random values of the range and at its borders: each face's normal lies within turn_bound of the
// offsets of its neutral normal turned by its mean angle, and two neighbours' mean angles within
// `apart`. Many faces bend (so the bounds are not met by a rigid
// turn) and many bounds leave a face room to spare (so they are not vacuous).
TEST(FoldCertificate, TheTurnBoundsHoldForEveryValue) {
  const Mesh m = grid(8, 1, 0.2, 3);
  const FoldCertifier certifier(m);
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(0, 1), centred(-1, 1);
  for (const bool separable : {false, true}) {
    Rule r;
    r.kind = RuleKind::rotation;
    r.axis = Eigen::Vector3f(0.3f, 1.0f, 0.2f).normalized();
    r.pivot = Eigen::Vector3f(0.5f, 0.4f, -0.8f);
    r.borders = {-50, -20, 0, 30, 80};
    const std::size_t nv = static_cast<std::size_t>(m.V.rows());
    for (std::size_t v = 0; v < nv; ++v) r.vertices.push_back(static_cast<int>(v));
    if (separable) {
      r.profile = {0.004f, 0.002f, 0.003f, 0.001f};
      for (std::size_t v = 0; v < nv; ++v)
        r.table.push_back(static_cast<float>(0.6 + 0.4 * m.V(Eigen::Index(v), 0) + 0.02 * centred(random)));
    } else {
      // Smooth across the grid (a slope per interval scaled by a ramp in x), with a little noise.
      for (std::size_t v = 0; v < nv; ++v)
        for (double slope : {0.004, 0.002, 0.003, 0.001})
          r.table.push_back(
              static_cast<float>(slope * (0.6 + 0.4 * m.V(Eigen::Index(v), 0) + 0.02 * centred(random))));
    }
    const double low = -70, high = 100;
    const FoldCertifier::TurnAngles angles(r, low, high);
    const SoundMesh& sound = certifier.sound();
    auto corners = [&](Eigen::Index f) { return std::array<int, 3>{m.F(f, 0), m.F(f, 1), m.F(f, 2)}; };
    std::vector<double> values{low, high, -50, -20, 30, 80};  // the ends and the borders
    for (int s = 0; s < 60; ++s) values.push_back(low + (high - low) * unit(random));
    int bending = 0, spare = 0;
    std::vector<double> coverage(static_cast<std::size_t>(r.intervals()));
    for (double F : values) {
      MatrixX3d P = m.V;
      apply_rule_reference(r, F, P);
      interval_coverage(r, F, coverage);
      auto angle_of = [&](int v) {
        double a = 0;
        for (int k = 0; k < r.intervals(); ++k) a += coverage[std::size_t(k)] * r.entry(std::size_t(v), k, 0);
        return a;
      };
      auto mean_of = [&](Eigen::Index f) {
        return (angle_of(m.F(f, 0)) + angle_of(m.F(f, 1)) + angle_of(m.F(f, 2))) / 3;
      };
      const Eigen::Vector3d axis = r.axis.cast<double>().normalized();
      for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
        auto cross = [&](const MatrixX3d& V) -> Eigen::Vector3d {
          const Eigen::Vector3d a = V.row(m.F(f, 0)), b = V.row(m.F(f, 1)), c = V.row(m.F(f, 2));
          return (b - a).cross(c - a);
        };
        const FoldCertifier::TurnAngles::Offsets o = angles.offsets(corners(f));
        std::array<double, 3> radius{};
        for (std::size_t k = 0; k < 3; ++k)
          radius[k] = angles.radius(m.V.row(m.F(f, Eigen::Index(k))).transpose());
        const double turn = certifier.turn_bound(int(f), o.off[1] * radius[1] + o.off[0] * radius[0],
                                                 o.off[2] * radius[2] + o.off[0] * radius[0]);
        const double mean = mean_of(f);
        const Eigen::Vector3d rigid = Eigen::AngleAxisd(mean, axis) * cross(m.V).normalized();
        const double off = std::acos(std::clamp(rigid.dot(cross(P).normalized()), -1.0, 1.0));
        ASSERT_LE(off, turn + 1e-9) << "face " << f << " value " << F;
        bending += off > 1e-4;
        spare += turn < 0.5;
        for (int g : sound.neighbours(int(f)))
          ASSERT_LE(std::abs(mean - mean_of(g)), angles.apart(corners(f), corners(g)) + 1e-12)
              << "faces " << f << ", " << g << " value " << F;
      }
    }
    EXPECT_GT(bending, 1000) << "separable " << separable;
    EXPECT_GT(spare, 1000) << "separable " << separable;
  }
}

// keeps_neighbours is its sum: over f's edge neighbours g, cos(min(pi, the neutral angle between
// their normals + f's turn + g's)), or for a g degenerate at neutral -1 once it turns and 0 while it
// does not; f keeps them when the sum is above kBoundSlack (a face the neighbour test leaves out,
// always). Turns from none to past folding, on a jittered grid with two faces made degenerate.
TEST(FoldCertificate, KeepsNeighboursIsItsSum) {
  Mesh m = grid(8, 1, 0.2, 6);
  m.V.row(m.F(20, 2)) = m.V.row(m.F(20, 1));  // face 20 and the faces around that corner: degenerate
  m.V.row(m.F(61, 0)) = 0.5 * (m.V.row(m.F(61, 1)) + m.V.row(m.F(61, 2)));
  const FoldCertifier certifier(m);
  const SoundMesh& sound = certifier.sound();
  auto normal = [&](int f) {
    const Eigen::Vector3d a = m.V.row(m.F(f, 0)), b = m.V.row(m.F(f, 1)), c = m.V.row(m.F(f, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    return std::pair{n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero(), n.norm()};
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0, 1);
  int kept = 0, not_kept = 0, degenerate = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<double> turn(static_cast<std::size_t>(m.F.rows()));
    const double most = 0.05 * trial;  // up to 3 radians
    for (double& t : turn) t = unit(rng) < 0.2 ? 0.0 : most * unit(rng);
    for (int f = 0; f < m.F.rows(); ++f) {
      bool want = true;
      if (!sound.left_out(f)) {
        double sum = 0;
        for (int g : sound.neighbours(f)) {
          const auto [ng, area] = normal(g);
          if (area > 0) {
            const double apart = std::acos(std::clamp(normal(f).first.dot(ng), -1.0, 1.0));
            sum += std::cos(std::min(std::numbers::pi, apart + turn[std::size_t(f)] + turn[std::size_t(g)]));
          } else {
            sum += turn[std::size_t(g)] > 0 ? -1.0 : 0.0;
            ++degenerate;
          }
        }
        want = sum > kBoundSlack;
      }
      EXPECT_EQ(certifier.keeps_neighbours(f, turn), want) << "face " << f << " trial " << trial;
      (want ? kept : not_kept) += 1;
    }
  }
  EXPECT_GT(kept, 1000);
  EXPECT_GT(not_kept, 1000);
  EXPECT_GT(degenerate, 50);
}

// with_neighbours: the faces given (in any order, repeated or not) and their edge neighbours,
// sorted, once each, call after call.
TEST(SoundMesh, WithNeighboursIsTheSortedUnionOfTheFacesAndTheirNeighbours) {
  const Mesh m = grid(8, 1, 0.2, 3);
  const SoundMesh sound(m);
  std::mt19937 rng(9);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<int> faces;
    for (int f = 0; f < m.F.rows(); ++f)
      if (rng() % 7 == 0) faces.push_back(f);
    if (trial % 2)
      faces.insert(faces.end(), faces.begin(), faces.begin() + static_cast<long>(faces.size() / 2));
    if (trial % 3) std::shuffle(faces.begin(), faces.end(), rng);
    std::vector<int> want = faces;
    for (int f : faces)
      for (int g : sound.neighbours(f)) want.push_back(g);
    std::sort(want.begin(), want.end());
    want.erase(std::unique(want.begin(), want.end()), want.end());
    EXPECT_EQ(sound.with_neighbours(faces), want) << "trial " << trial;
  }
  EXPECT_TRUE(sound.with_neighbours({}).empty());
}

// any_fold says whether folds() counts any, on poses that fold some faces and on poses that fold none.
TEST(SoundMesh, AnyFoldIsWhetherFoldsCountsOne) {
  const Mesh m = grid(8, 1, 0.2, 4);
  const SoundMesh sound(m);
  std::vector<int> all(static_cast<std::size_t>(m.F.rows()));
  for (std::size_t f = 0; f < all.size(); ++f) all[f] = static_cast<int>(f);
  std::mt19937 rng(2);
  std::normal_distribution<double> jolt(0, 1);
  int folding = 0;
  for (int trial = 0; trial < 40; ++trial) {
    MatrixX3d P = m.V;
    const double size = 0.01 * trial;  // from nothing to a jolt of a cell's size
    for (Eigen::Index v = 0; v < P.rows(); ++v)
      for (int c = 0; c < 3; ++c) P(v, c) += size * jolt(rng) / 8;
    const int n = sound.folds(P, all);
    EXPECT_EQ(sound.any_fold(P, all), n > 0) << "trial " << trial;
    folding += n > 0;
  }
  EXPECT_GT(folding, 5);
  EXPECT_LT(folding, 40);
}

}  // namespace
}  // namespace fae
