// The reach (fae/rules/reach.hpp): weights raised until a translation over its working range keeps
// every face, checked against the certificate and the area measured directly.
#include "fae/rules/reach.hpp"

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "grid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

#include "fae/rules/fold_certificate.hpp"
#include "fae/rules/joint_limit.hpp"

namespace fae {
namespace {

using testing::grid;

// The translation rule of weights w over domain, by `step` a unit of value.
Rule translation(const std::vector<int>& domain, const std::vector<float>& w, const Eigen::Vector3d& step) {
  Rule r;
  r.borders = {-1, 0, 1};
  r.vertices.assign(domain.begin(), domain.end());
  for (float x : w)
    for (int k = 0; k < 2; ++k)
      r.table.insert(r.table.end(), {float(x * step.x()), float(x * step.y()), float(x * step.z())});
  return r;
}

// A domain of vertex `centre` at weight 1 and its neighbours at 0.
std::pair<std::vector<int>, std::vector<float>> point_and_ring(const VertexAdjacency& adjacency, int centre) {
  std::vector<int> domain{centre};
  for (int v : adjacency.of(centre)) domain.push_back(v);
  std::vector<float> w(domain.size(), 0.0f);
  w[0] = 1;
  return {domain, w};
}

// A point in the middle of a 20 x 20 grid pushed along +x by 0.3 (six cells) at value 100, its
// weight falling to 0 within one cell: the face ahead of it folds at 1/6 of the way. After the
// reach every face keeps 0.2 of its area at the end: the fall-off ahead grows to at least
// 0.3 / 0.8 long; the point keeps weight 1, no weight falls, the domain grows ahead of the motion
// and not behind it.
TEST(Reach, MakesATranslationFoldFreeOverItsRange) {
  const Mesh m = grid(20);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  const int centre = 10 * 21 + 10;
  auto [domain, w] = point_and_ring(adjacency, centre);
  const std::vector<float> before = w;
  const Eigen::Vector3d step(0.003, 0, 0);
  const FoldCertifier certifier(m);
  FoldOptions area;
  area.neighbour_samples = 0;
  EXPECT_LT(certifier.certify(translation(domain, w, step), 0, 100, area).high, 30);

  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  ReachEnd end;
  end.displacement = 100 * step;
  const ReachRegion region{blocked, {}, m.V.row(centre).transpose(), 10.0};
  const ReachMesh mesh(m);
  const ReachReport report =
      mesh.reach(std::span<const ReachEnd>(&end, 1), region, ReachOptions{}, domain, w);
  EXPECT_GT(report.added, 0);
  EXPECT_EQ(report.unmet, 0);
  EXPECT_EQ(w[0], 1.0f);
  for (std::size_t i = 0; i < before.size(); ++i) EXPECT_GE(w[i], before[i]);
  const CertifiedRange c = certifier.certify(translation(domain, w, step), 0, 100, area);
  EXPECT_GE(c.high, 100 - 1e-6);
  // Ahead of the point (larger x, same row) the weight falls no faster than 0.8 / 0.3 a unit.
  for (int x = 11; x <= 20; ++x) {
    const int v = 10 * 21 + x;
    const auto it = std::find(domain.begin(), domain.end(), v);
    const double wv = it == domain.end() ? 0.0 : w[static_cast<std::size_t>(it - domain.begin())];
    EXPECT_GE(wv, 1 - (x - 10) / 20.0 * (0.8 / 0.3) - 1e-3) << "x " << x;
  }
  // Behind it (it stretches there) nothing was added beyond the neighbours.
  for (int x = 0; x <= 8; ++x)
    EXPECT_EQ(std::find(domain.begin(), domain.end(), 10 * 21 + x), domain.end()) << "x " << x;
}

// Pushed both ways on a jittered grid, where a face's least raise can overshoot the vertex that
// pushes it: no vertex is raised above every one of its neighbours (the weight that pushes it
// caps it), so the weights do not ratchet up to 1 across the region, and the fall-off ahead stays
// within a few times its least length; every face keeps its margin at both ends.
TEST(Reach, NoVertexIsRaisedAboveTheWeightThatPushesIt) {
  const Mesh m = grid(40, 1, 0.35, 7);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  const int centre = 20 * 41 + 20;
  auto [domain, w] = point_and_ring(adjacency, centre);
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  std::array<ReachEnd, 2> ends;
  ends[0].displacement = Eigen::Vector3d(0.08, 0.03, 0);
  ends[1].displacement = -ends[0].displacement;
  const Eigen::Vector3d p0 = m.V.row(centre).transpose();
  const ReachRegion region{blocked, {}, p0, 10.0};
  const ReachReport report = ReachMesh(m).reach(ends, region, ReachOptions{}, domain, w);
  EXPECT_EQ(report.unmet, 0);
  std::vector<double> weight(static_cast<std::size_t>(m.V.rows()), 0.0);
  for (std::size_t i = 0; i < domain.size(); ++i) weight[static_cast<std::size_t>(domain[i])] = w[i];
  const double least = ends[0].displacement.norm() / (1 - ReachOptions{}.margin);
  for (std::size_t i = 1; i < domain.size(); ++i) {
    const int v = domain[i];
    double most = 0;
    for (int q : adjacency.of(v)) most = std::max(most, weight[static_cast<std::size_t>(q)]);
    EXPECT_LE(w[i], most + 1e-6) << "vertex " << v;
    const double d = (m.V.row(v).transpose() - p0).norm();
    if (d > 4 * least) {
      EXPECT_EQ(w[i], 0.0f) << "vertex " << v << " at " << d;
    }
  }
  const FoldCertifier certifier(m);
  FoldOptions area;
  area.neighbour_samples = 0;
  const CertifiedRange c =
      certifier.certify(translation(domain, w, ends[0].displacement / 100), -100, 100, area);
  EXPECT_LE(c.low, -100 + 1e-6);
  EXPECT_GE(c.high, 100 - 1e-6);
}

// With a strain limit the skin behind the motion is carried too: no edge's ends differ in weight
// by more than strain x its length / the travel, so none stretches past 1 + strain of its length
// (pulled 0.3 on a grid of 0.05 cells, the limit 2: the fall-off behind grows to 3 cells).
TEST(Reach, AStrainLimitCarriesTheSkinBehind) {
  const Mesh m = grid(20);
  const int centre = 10 * 21 + 10;
  std::vector<int> domain{centre};
  std::vector<float> w{1.0f};
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  ReachEnd end;
  end.displacement = Eigen::Vector3d(0.3, 0, 0);
  const ReachRegion region{blocked, {}, m.V.row(centre).transpose(), 10.0};
  ReachOptions options;
  options.strain = 2;
  const ReachReport report =
      ReachMesh(m).reach(std::span<const ReachEnd>(&end, 1), region, options, domain, w);
  EXPECT_EQ(report.unmet, 0);
  std::vector<double> weight(static_cast<std::size_t>(m.V.rows()), 0.0);
  for (std::size_t i = 0; i < domain.size(); ++i) weight[static_cast<std::size_t>(domain[i])] = w[i];
  MatrixX3d posed = m.V;
  for (Eigen::Index v = 0; v < m.V.rows(); ++v)
    posed.row(v) += weight[static_cast<std::size_t>(v)] * end.displacement.transpose();
  double worst = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = m.F(f, k), b = m.F(f, (k + 1) % 3);
      worst = std::max(worst, (posed.row(a) - posed.row(b)).norm() / (m.V.row(a) - m.V.row(b)).norm() - 1);
    }
  EXPECT_LE(worst, 2 + 1e-5);
  EXPECT_GT(worst, 1.5);  // the limit is what holds it, not a wider fall-off than it needs
  // Behind the point (it stretches there) the weight falls by at most 2 x 0.05 / 0.3 a cell.
  EXPECT_GE(weight[10 * 21 + 9], 2.0 / 3 - 1e-5);
  EXPECT_GE(weight[10 * 21 + 8], 1.0 / 3 - 1e-5);
}

// A brow raised on a fine mesh whose columns lean across the motion (on builtin:100000 they drift
// about 0.07 sideways a unit up the forehead): the faces at the side of the fall-off fold by the
// sideways part of the shear, and the least-squares raise meets each by lifting the vertex ahead
// (the largest g) to the weight below it, so a ridge one vertex wide runs on up and reaches the
// edge of the region with weight left (faces unmet). Raised to a common level instead, each such
// face lifts the vertex beside too: the fall-off widens and ends inside the region (no face
// unmet), every face keeps its margin, and no vertex is raised above every neighbour.
TEST(Reach, CommonLevelsWidenAFallOffWhereARidgeWouldRunOn) {
  Mesh m = grid(60);
  for (Eigen::Index v = 0; v < m.V.rows(); ++v) m.V(v, 0) += 0.07 * m.V(v, 1);
  const int row = 12;
  std::vector<int> domain;
  std::vector<float> start;
  for (int x = 0; x <= 60; ++x)  // 1 at x = 0.5, falling to 0 at 0.1 either side
    if (const double w = 1 - std::abs(x / 60.0 - 0.5) / 0.1; w > 0) {
      domain.push_back(row * 61 + x);
      start.push_back(static_cast<float>(w));
    }
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  ReachEnd end;
  end.displacement = Eigen::Vector3d(0, 0.25, 0);
  const Eigen::Vector3d centre = m.V.row(row * 61 + 30).transpose();
  const ReachRegion region{blocked, {}, centre, 0.55};
  const ReachMesh mesh(m);
  auto run = [&](bool common_level, std::vector<int>& d, std::vector<float>& w) {
    d = domain;
    w = start;
    ReachOptions options;
    options.common_level = common_level;
    return mesh.reach(std::span<const ReachEnd>(&end, 1), region, options, d, w);
  };
  std::vector<int> d_ls, d_cl;
  std::vector<float> w_ls, w_cl;
  EXPECT_GT(run(false, d_ls, w_ls).unmet, 0);
  EXPECT_EQ(run(true, d_cl, w_cl).unmet, 0);
  std::vector<double> weight(static_cast<std::size_t>(m.V.rows()), 0.0);
  for (std::size_t i = 0; i < d_cl.size(); ++i) weight[static_cast<std::size_t>(d_cl[i])] = w_cl[i];
  const VertexAdjacency adjacency = vertex_adjacency(m);
  for (std::size_t i = 0; i < d_cl.size(); ++i) {
    if (i < start.size()) {
      EXPECT_GE(w_cl[i], start[i]);  // raised, never lowered
      continue;
    }
    double most = 0;
    for (int q : adjacency.of(d_cl[i])) most = std::max(most, weight[static_cast<std::size_t>(q)]);
    EXPECT_LE(w_cl[i], most + 1e-6) << "vertex " << d_cl[i];
  }
  // The translation keeps every face's margin over its whole range.
  const FoldCertifier certifier(m);
  FoldOptions area;
  area.neighbour_samples = 0;
  area.margin = ReachOptions{}.margin - 1e-4;  // (to the rounding of float weights)
  EXPECT_GE(certifier.certify(translation(d_cl, w_cl, end.displacement / 100), 0, 100, area).high,
            100 - 1e-6);
}

// Smoothing first (ReachOptions::smooth): each pass raises every vertex that may move to the mean
// of its neighbours' weights where that is more, so k passes spread a point's weight k rings out
// and no further, never lowering one, each ring's weights below the ring inside it (a push too
// small to fold anything leaves the rest to the smoothing alone).
TEST(Reach, SmoothingSpreadsTheWeightsOneRingAPass) {
  const Mesh m = grid(20);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  const int centre = 10 * 21 + 10;
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  ReachEnd end;
  end.displacement = Eigen::Vector3d(1e-6, 0, 0);
  const ReachRegion region{blocked, {}, m.V.row(centre).transpose(), 10.0};
  const ReachMesh mesh(m);
  for (int passes : {0, 1, 3}) {
    auto [domain, w] = point_and_ring(adjacency, centre);
    ReachOptions options;
    options.smooth = passes;
    mesh.reach(std::span<const ReachEnd>(&end, 1), region, options, domain, w);
    std::vector<double> weight(static_cast<std::size_t>(m.V.rows()), 0.0);
    for (std::size_t i = 0; i < domain.size(); ++i) weight[static_cast<std::size_t>(domain[i])] = w[i];
    EXPECT_EQ(weight[static_cast<std::size_t>(centre)], 1.0);
    // Rings by edges from the point.
    std::vector<int> ring(static_cast<std::size_t>(m.V.rows()), -1);
    std::vector<int> now{centre};
    ring[static_cast<std::size_t>(centre)] = 0;
    for (int r = 1; !now.empty(); ++r) {
      std::vector<int> next;
      for (int v : now)
        for (int q : adjacency.of(v))
          if (ring[static_cast<std::size_t>(q)] < 0) ring[static_cast<std::size_t>(q)] = r, next.push_back(q);
      now = std::move(next);
    }
    std::vector<double> least(40, 2.0), most(40, 0.0);
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) {
      const int r = ring[static_cast<std::size_t>(v)];
      const double x = weight[static_cast<std::size_t>(v)];
      least[static_cast<std::size_t>(r)] = std::min(least[static_cast<std::size_t>(r)], x);
      most[static_cast<std::size_t>(r)] = std::max(most[static_cast<std::size_t>(r)], x);
      if (r >= 1 && r <= passes) {
        EXPECT_GT(x, 0.0) << passes << " passes, ring " << r;
      }
      if (r > passes) {
        EXPECT_EQ(x, 0.0) << passes << " passes, ring " << r;
      }
    }
    for (int r = 1; r <= passes; ++r)
      EXPECT_LT(most[static_cast<std::size_t>(r)], least[static_cast<std::size_t>(r - 1)] + 1e-12)
          << "ring " << r;
  }
}

// A vertex the region does not allow is not raised, and the face that needed it is reported.
TEST(Reach, LeavesWhatItMayNotMoveAndSaysSo) {
  const Mesh m = grid(8);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  const int centre = 4 * 9 + 4;
  std::vector<int> domain{centre};
  std::vector<float> w{1.0f};
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 1);  // nothing but the point
  blocked[static_cast<std::size_t>(centre)] = 0;
  ReachEnd end;
  end.displacement = Eigen::Vector3d(0.2, 0, 0);
  const ReachRegion region{blocked, {}, m.V.row(centre).transpose(), 10.0};
  const ReachReport report =
      ReachMesh(m).reach(std::span<const ReachEnd>(&end, 1), region, ReachOptions{}, domain, w);
  EXPECT_EQ(report.added, 0);
  EXPECT_GT(report.unmet, 0);
  EXPECT_EQ(domain.size(), 1u);
}

// One ReachMesh serves every FAP of a head in turn: what a call raises does not depend on the
// calls before it (it once did: a face seen by an earlier call in the round of the same number
// was taken as seen already, and a brow's lowering was left folding by the lid).
TEST(Reach, ACallDoesNotDependOnTheCallsBefore) {
  const Mesh m = grid(30, 1, 0.3, 3);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  auto run = [&](const ReachMesh& mesh, int centre, const Eigen::Vector3d& d) {
    auto [domain, w] = point_and_ring(adjacency, centre);
    ReachEnd end;
    end.displacement = d;
    const ReachRegion region{blocked, {}, m.V.row(centre).transpose(), 10.0};
    mesh.reach(std::span<const ReachEnd>(&end, 1), region, ReachOptions{}, domain, w);
    return std::make_pair(domain, w);
  };
  const ReachMesh fresh(m), used(m);
  // Before it, a push too small to raise anything: one round, and the last look at its faces.
  run(used, 15 * 31 + 15, Eigen::Vector3d(1e-4, 0, 0));
  const Eigen::Vector3d d(0.3, -0.1, 0);
  const auto expected = run(fresh, 15 * 31 + 15, d);
  const auto got = run(used, 15 * 31 + 15, d);
  EXPECT_GT(expected.first.size(), 20u);
  EXPECT_EQ(got.first, expected.first);
  EXPECT_EQ(got.second, expected.second);
}

// A rule whose feature point slides out and comes back (a brow sliding up and back over the
// ridge): each vertex moves by its weight times the point's path, which goes along +x by 0.3 at
// value 50 and back to 0.05 at 100. The face ahead of the point folds on the way and not at the
// end, so the end alone asks the reach for nothing; reach_ends also reads the path where it turns,
// and with it the rule is certified over the whole range. A straight path is read at its end only.
TEST(Reach, ReadsAPathWhereItTurns) {
  const Mesh m = grid(20);
  const VertexAdjacency adjacency = vertex_adjacency(m);
  const int centre = 10 * 21 + 10;
  const Eigen::Vector3d p0 = m.V.row(centre).transpose();
  auto slide = [](const std::vector<float>& w, const std::vector<int>& domain, const Eigen::Vector3d& out,
                  const Eigen::Vector3d& back) {
    Rule r;
    r.borders = {-1, 0, 50, 100};
    r.vertices.assign(domain.begin(), domain.end());
    for (float x : w)
      for (const Eigen::Vector3d& s : {Eigen::Vector3d::Zero().eval(), (out / 50).eval(), (back / 50).eval()})
        r.table.insert(r.table.end(), {float(x * s.x()), float(x * s.y()), float(x * s.z())});
    return r;
  };
  const Eigen::Vector3d out(0.3, 0, 0), back(-0.25, 0, 0);
  auto [domain, w] = point_and_ring(adjacency, centre);
  const FoldCertifier certifier(m);
  FoldOptions area;
  area.neighbour_samples = 0;
  EXPECT_LT(certifier.certify(slide(w, domain, out, back), 0, 100, area).high, 30);

  const std::vector<ReachEnd> ends = reach_ends(slide(w, domain, out, back), centre, p0, 0, 100);
  ASSERT_EQ(ends.size(), 2u);  // the turn at 50, then the end
  EXPECT_NEAR((ends[0].displacement - out).norm(), 0, 1e-6);
  EXPECT_NEAR((ends[1].displacement - (out + back)).norm(), 0, 1e-6);
  std::vector<char> blocked(static_cast<std::size_t>(m.V.rows()), 0);
  const ReachRegion region{blocked, {}, p0, 10.0};
  const ReachMesh mesh(m);
  auto only_end = std::make_pair(domain, w);
  mesh.reach(std::span<const ReachEnd>(&ends[1], 1), region, ReachOptions{}, only_end.first, only_end.second);
  EXPECT_LT(certifier.certify(slide(only_end.second, only_end.first, out, back), 0, 100, area).high, 30);
  const ReachReport report = mesh.reach(ends, region, ReachOptions{}, domain, w);
  EXPECT_EQ(report.unmet, 0);
  EXPECT_GE(certifier.certify(slide(w, domain, out, back), 0, 100, area).high, 100 - 1e-6);

  // Straight: out to 0.3 at 50 and on to 0.6 at 100, one end.
  EXPECT_EQ(reach_ends(slide(w, domain, out, out), centre, p0, 0, 100).size(), 1u);
}

// A ray of two rules is the sum of their effects at the ray's values.
TEST(JointLimits, AlongARayTheRulesAddUp) {
  const Mesh m = grid(4);
  std::vector<int> all(static_cast<std::size_t>(m.V.rows()));
  for (std::size_t v = 0; v < all.size(); ++v) all[v] = static_cast<int>(v);
  std::vector<float> wa(all.size()), wb(all.size());
  for (std::size_t v = 0; v < all.size(); ++v)
    wa[v] = float(m.V(Eigen::Index(v), 0)), wb[v] = float(m.V(Eigen::Index(v), 1));
  Rule a = translation(all, wa, {0.01, 0, 0}), b = translation(all, wb, {0, 0.02, 0.01});
  a.borders = {-50, 0, 20, 60};  // three intervals, the last one steeper
  a.table.clear();
  for (float x : wa)
    for (float k : {1.0f, 1.0f, 3.0f}) a.table.insert(a.table.end(), {0.01f * x * k, 0, 0});
  const Rule* rules[] = {&a, &b};
  const double rates[] = {80, -30};
  const Rule ray = along_ray(rules, rates);
  for (double t : {0.1, 0.25, 0.5, 0.9, 1.0}) {
    MatrixX3d want = m.V, got = m.V;
    apply_rule_reference(a, rates[0] * t, want);
    MatrixX3d wb_ = m.V;
    apply_rule_reference(b, rates[1] * t, wb_);
    want += wb_ - m.V;
    apply_rule_reference(ray, t, got);
    EXPECT_LT((want - got).cwiseAbs().maxCoeff(), 1e-6) << "t " << t;
  }
}

// A turn read as a displacement over part of its values: the intervals that meet [low, high] and
// only those, each as the whole turn's bit for bit, so that over [low, high] the path is the same.
TEST(JointLimits, AsDisplacementOverARangeIsTheWholeTurnThere) {
  const Mesh m = grid(4);
  Rule turn;
  turn.kind = RuleKind::rotation;
  turn.axis = {0, 0, 1};
  turn.pivot = {0.5f, -1, 0};
  for (int b = -600; b <= 600; b += 8) turn.borders.push_back(float(b));  // 150 intervals
  for (int v = 0; v < m.V.rows(); ++v) {
    turn.vertices.push_back(v);
    for (int k = 0; k < turn.intervals(); ++k)
      turn.table.push_back(1e-4f * float(1 + v % 5) * (1 + 0.5f * std::sin(0.1f * float(k + v))));
  }
  const Rule whole = as_displacement(turn, m);
  ASSERT_GT(whole.intervals(), 60);  // every other border picked
  for (auto [low, high] : {std::pair{-131.0, 250.0}, {0.0, 40.0}, {-16.0, 0.0}, {-1e4, 1e4}}) {
    const Rule part = as_displacement(turn, m, low, high);
    // The intervals that meet [low, high], first to last.
    int first = 0, last = whole.intervals();
    while (whole.borders[std::size_t(first) + 1] <= low) ++first;
    while (whole.borders[std::size_t(last) - 1] >= high) --last;
    ASSERT_EQ(part.borders,
              std::vector<float>(whole.borders.begin() + first, whole.borders.begin() + last + 1))
        << low << " " << high;
    EXPECT_EQ(part.vertices, whole.vertices);
    for (int k = 0; k < part.intervals(); ++k)
      for (std::size_t i = 0; i < whole.vertices.size(); ++i)
        for (int c = 0; c < 3; ++c) EXPECT_EQ(part.entry(i, k, c), whole.entry(i, k + first, c));
    for (double F : {low, 0.3 * low, 0.6 * high, high}) {
      MatrixX3d a = m.V, b = m.V;
      apply_rule_reference(whole, F, a);
      apply_rule_reference(part, F, b);
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12) << "F " << F;
    }
  }
}

// A ray's plan: the rules' vertices (those kept, when some are) sorted once each, and each rule's
// (index, place) pairs in its own order; a scratch index given for many calls comes back as it was
// (-1 everywhere) and changes nothing.
TEST(JointLimits, ARayPlanIsTheRulesVerticesOnceEach) {
  const Mesh m = grid(6);
  std::mt19937 rng(5);
  std::vector<std::int32_t> index(static_cast<std::size_t>(m.V.rows()), -1);
  for (int trial = 0; trial < 20; ++trial) {
    std::array<Rule, 3> rules;
    for (Rule& r : rules) {
      for (int v = 0; v < m.V.rows(); ++v)
        if (rng() % 3 == 0) r.vertices.push_back(v);
      std::shuffle(r.vertices.begin(), r.vertices.end(), rng);
    }
    std::vector<std::int32_t> keep;
    for (int v = 0; v < m.V.rows(); ++v)
      if (rng() % 2 == 0) keep.push_back(v);
    std::shuffle(keep.begin(), keep.end(), rng);
    const Rule* rs[] = {&rules[0], &rules[1], &rules[2]};
    for (const std::vector<std::int32_t>* k : {static_cast<const std::vector<std::int32_t>*>(nullptr),
                                               static_cast<const std::vector<std::int32_t>*>(&keep)}) {
      std::vector<std::int32_t> want;
      for (const Rule& r : rules)
        for (std::int32_t v : r.vertices)
          if (!k || std::find(k->begin(), k->end(), v) != k->end()) want.push_back(v);
      std::sort(want.begin(), want.end());
      want.erase(std::unique(want.begin(), want.end()), want.end());
      for (std::vector<std::int32_t>* scratch : {static_cast<std::vector<std::int32_t>*>(nullptr), &index}) {
        const RayPlan plan = plan_ray(rs, k, scratch);
        EXPECT_EQ(plan.vertices, want);
        ASSERT_EQ(plan.places.size(), 3u);
        for (std::size_t i = 0; i < 3; ++i) {
          std::vector<std::pair<std::size_t, std::size_t>> places;
          for (std::size_t q = 0; q < rules[i].vertices.size(); ++q)
            if (const auto it = std::find(want.begin(), want.end(), rules[i].vertices[q]); it != want.end())
              places.emplace_back(q, static_cast<std::size_t>(it - want.begin()));
          EXPECT_EQ(plan.places[i], places);
        }
      }
    }
    EXPECT_TRUE(std::all_of(index.begin(), index.end(), [](std::int32_t x) { return x == -1; }));
  }
}

// The joints' face bounds hold whatever the FAPs do together: three rules of random directions per
// vertex and interval (so that no face moves along one line) on a jittered grid, each on a random
// side up to an end inside or beyond its borders, sent together at random values of those sides:
// every face keeps at least its neutral area plus the rules' drops less the cross terms, and its
// E1 x E2 changes by no more than the bound on its change. Each rule alone reaches its drop (the
// least area sampled finely is within rounding of the drop's least), and many drops are deep, so
// the bounds are not met by being loose.
TEST(JointLimits, TheFaceBoundsHoldForAnyValuesSentTogether) {
  const Mesh m = grid(8, 1, 0.2, 7);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0, 1), centred(-1, 1);
  const std::size_t nv = static_cast<std::size_t>(m.V.rows());
  std::array<Rule, 3> rules;
  for (Rule& r : rules) {
    r.borders = {-60, -20, 0, 30, 80};
    for (std::size_t v = 0; v < nv; ++v)
      if (unit(random) < 0.8) r.vertices.push_back(static_cast<int>(v));
    for (std::size_t i = 0; i < r.vertices.size() * 4 * 3; ++i)
      r.table.push_back(static_cast<float>(0.0012 * centred(random)));
  }
  auto slots = [&](const Rule& r, int f) {
    std::array<int, 3> s{};
    for (int k = 0; k < 3; ++k) {
      const auto it = std::find(r.vertices.begin(), r.vertices.end(), m.F(f, k));
      s[std::size_t(k)] = it == r.vertices.end() ? -1 : static_cast<int>(it - r.vertices.begin());
    }
    return s;
  };
  auto cross_of = [&](const MatrixX3d& P, int f) -> Eigen::Vector3d {
    const Eigen::Vector3d a = P.row(m.F(f, 0)), b = P.row(m.F(f, 1)), c = P.row(m.F(f, 2));
    return (b - a).cross(c - a);
  };
  int deep = 0;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const int face = static_cast<int>(f);
    const Eigen::Vector3d c0 = cross_of(m.V, face), n0 = c0.normalized();
    const double A0 = c0.norm();
    const Eigen::Vector3d E1 = m.V.row(m.F(f, 1)) - m.V.row(m.F(f, 0)),
                          E2 = m.V.row(m.F(f, 2)) - m.V.row(m.F(f, 0));
    for (int trial = 0; trial < 8; ++trial) {
      std::array<double, 3> end{};
      std::array<FaceBound, 3> b;
      for (std::size_t i = 0; i < 3; ++i) {
        end[i] = trial & (1 << i) ? 50.0 + 60 * unit(random) : -(10.0 + 70 * unit(random));
        b[i] = face_bound(rules[i], m, face, slots(rules[i], face), end[i]);
      }
      if (trial == 0) {  // each rule alone reaches its drop
        for (std::size_t i = 0; i < 3; ++i) {
          // Finely, and at the borders (where the area's slope turns).
          std::vector<double> values;
          for (int s = 0; s <= 4000; ++s) values.push_back(end[i] * s / 4000);
          for (float border : rules[i].borders)
            if (border * end[i] > 0 && std::abs(border) < std::abs(end[i])) values.push_back(border);
          double least = A0;
          for (double value : values) {
            MatrixX3d P = m.V;
            apply_rule_reference(rules[i], value, P);
            least = std::min(least, n0.dot(cross_of(P, face)));
          }
          EXPECT_NEAR(least - A0, b[i].drop, 1e-6 * A0) << "face " << face << " rule " << i;
          deep += b[i].drop < -0.2 * A0;
        }
      }
      double floor = A0, G1 = 0, G2 = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        floor += b[i].drop, G1 += b[i].c1, G2 += b[i].c2;
        for (std::size_t j = 0; j < 3; ++j)
          if (i != j) floor -= b[i].t1 * b[j].t2;
      }
      const double change = E1.norm() * G2 + G1 * E2.norm() + G1 * G2;
      for (int sample = 0; sample < 40; ++sample) {
        MatrixX3d P = m.V;
        for (std::size_t i = 0; i < 3; ++i) {
          MatrixX3d one = m.V;
          apply_rule_reference(rules[i], end[i] * (sample == 0 ? 1.0 : unit(random)), one);
          P += one - m.V;
        }
        const Eigen::Vector3d c = cross_of(P, face);
        ASSERT_GE(n0.dot(c), floor - 1e-9 * A0) << "face " << face << " trial " << trial;
        ASSERT_LE((c - c0).norm(), change + 1e-9 * A0) << "face " << face << " trial " << trial;
      }
    }
  }
  EXPECT_GT(deep, 20);
}

// The gates apply() reads first change nothing: random joints and triples (random reaches, some
// FAPs in several of them), random frames (values inside, beyond and at the ends of the ranges, 0
// and both signs), drawn back with the gates and without (a copy of the joints, not indexed), bit
// for bit; many frames are drawn back and many left as they are, so that both ways through a gate
// are compared.
TEST(JointLimits, TheGatesChangeNothing) {
  std::mt19937 random(12);
  std::uniform_real_distribution<double> unit(0, 1);
  std::uniform_int_distribution<int> fap(3, 12);
  JointLimits gated;
  auto low = [](int n) { return -100.0 - 10 * n; };
  auto high = [](int n) { return 50.0 + 7 * n; };
  auto reach = [&] { return unit(random) < 0.3 ? 1.0f : static_cast<float>(0.3 + 0.7 * unit(random)); };
  for (int k = 0; k < 30; ++k) {
    JointLimits::Joint j;
    j.a = fap(random);
    do j.b = fap(random);
    while (j.b == j.a);
    j.a_low = low(j.a), j.a_high = high(j.a), j.b_low = low(j.b), j.b_high = high(j.b);
    for (float& r : j.reach) r = reach();
    gated.joints.push_back(j);
  }
  for (int k = 0; k < 40; ++k) {
    JointLimits::Triple t;
    t.fap = {3 + k % 10, 3 + (k + 3) % 10, 3 + (k + 7) % 10};
    for (std::size_t i = 0; i < 3; ++i) t.low[i] = low(t.fap[i]), t.high[i] = high(t.fap[i]);
    for (float& r : t.reach) r = reach();
    gated.triples.push_back(t);
  }
  JointLimits plain = gated;
  gated.index();
  int changed = 0, untouched = 0;
  for (int frame = 0; frame < 2000; ++frame) {
    FapValues values{};
    const double scale = frame % 3 == 0 ? 0.3 : frame % 3 == 1 ? 0.8 : 1.5;
    for (int n = 3; n <= 12; ++n) {
      const double u = unit(random);
      values[std::size_t(n)] = u < 0.1    ? 0.0
                               : u < 0.15 ? high(n)
                                          : (2 * unit(random) - 1) * scale * high(n) * 1.5;
    }
    FapValues a = values, b = values;
    gated.apply(a);
    plain.apply(b);
    for (int n = 0; n <= kFapCount; ++n)
      ASSERT_EQ(a[std::size_t(n)], b[std::size_t(n)]) << "frame " << frame << " FAP " << n;
    (a == values ? untouched : changed)++;
  }
  EXPECT_GT(changed, 100);
  EXPECT_GT(untouched, 100);
}

}  // namespace
}  // namespace fae
