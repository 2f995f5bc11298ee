#include "fae/rules/joint_limit.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <numbers>
#include <span>

#include "fae/core/fap_table.hpp"
#include "fae/core/working_range.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/rules/sound_mesh.hpp"

namespace fae {
namespace {

constexpr double kStep = std::numbers::pi / 2 / (JointLimits::kAngles + 1);  // 22.5 degrees

// The index of 0 among a rule's borders.
std::size_t zero_of(const std::vector<float>& borders) {
  return static_cast<std::size_t>(std::find(borders.begin(), borders.end(), 0.0f) - borders.begin());
}

// Sorted ranges with an element in common.
bool meet(const std::vector<int>& a, const std::vector<int>& b) {
  for (std::size_t i = 0, j = 0; i < a.size() && j < b.size();) {
    if (a[i] == b[j]) return true;
    a[i] < b[j] ? ++i : ++j;
  }
  return false;
}

}  // namespace

void JointLimits::apply(const Joint& j, double& a, double& b) noexcept {
  const double va = std::clamp(a, j.a_low, j.a_high), vb = std::clamp(b, j.b_low, j.b_high);
  const double ra = va < 0 ? -j.a_low : j.a_high, rb = vb < 0 ? -j.b_low : j.b_high;
  if (va == 0 || vb == 0 || !(ra > 0) || !(rb > 0)) return;
  const double na = std::abs(va) / ra, nb = std::abs(vb) / rb;
  const int quadrant = (va > 0 ? 2 : 0) + (vb > 0 ? 1 : 0);
  // The pair is drawn back where max(na, nb) exceeds the reach at its angle (below: q / edge is
  // max(na, nb)), which is nowhere less than the quadrant's least stored reach: inside it, done.
  const float* stored = &j.reach[static_cast<std::size_t>(quadrant * kAngles)];
  if (std::max(na, nb) <= std::min(1.0f, *std::min_element(stored, stored + kAngles))) return;
  const double theta = std::atan2(nb, na);  // (0, pi/2)
  // The reach at theta, linear between the stored directions (1 on the axes).
  const double s = theta / kStep;
  const int k = std::min(static_cast<int>(s), kAngles);
  const double t = s - k;
  auto reach_at = [&](int i) {
    return i <= 0 || i > kAngles ? 1.0
                                 : double(j.reach[static_cast<std::size_t>(quadrant * kAngles + i - 1)]);
  };
  const double f = (1 - t) * reach_at(k) + t * reach_at(k + 1);
  const double edge = 1 / std::max(std::cos(theta), std::sin(theta));
  const double q = std::hypot(na, nb), allowed = f * edge;
  if (!(q > allowed * (1 + 1e-9))) return;  // (the square's edge itself, up to rounding, is in)
  a = va * allowed / q;
  b = vb * allowed / q;
}

void JointLimits::apply(const Triple& t, std::array<double*, 3> v) noexcept {
  std::array<double, 3> x{}, u{};
  int octant = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    x[i] = std::clamp(*v[i], t.low[i], t.high[i]);
    const double r = x[i] < 0 ? -t.low[i] : t.high[i];
    if (x[i] == 0 || !(r > 0)) return;
    u[i] = std::abs(x[i]) / r;
    octant |= (x[i] > 0 ? 4 : 0) >> i;
  }
  const double lo = std::min({u[0], u[1], u[2]}), hi = std::max({u[0], u[1], u[2]});
  const float* reach = &t.reach[static_cast<std::size_t>(octant * kDirections)];
  if (hi <= *std::min_element(reach, reach + kDirections)) return;  // inside every ray's reach
  // The point's direction d = u / hi; the reach there from the sampled directions, weighted by
  // inverse squared distance (exact at each), relaxing to 1 as d's smallest part goes from 1/2 to
  // 0 (a FAP near 0: the pairs' joints take over).
  double sum = 0, weight = 0;
  for (int k = 0; k < kDirections; ++k) {
    const auto& e = kTripleDirections[static_cast<std::size_t>(k)];
    double d2 = 0;
    for (std::size_t i = 0; i < 3; ++i) d2 += (u[i] / hi - e[i]) * (u[i] / hi - e[i]);
    const double r = reach[k];
    if (d2 < 1e-12) {
      sum = r, weight = 1;
      break;
    }
    sum += r / d2;
    weight += 1 / d2;
  }
  const double fade = std::min(1.0, 2 * lo / hi);
  const double allowed = 1 - (1 - sum / weight) * fade;
  if (!(hi > allowed * (1 + 1e-9))) return;
  for (std::size_t i = 0; i < 3; ++i) *v[i] = x[i] * allowed / hi;
}

void JointLimits::index() {
  gates_.clear();
  // Each FAP's range as its joints and triples have it; one that two of them differ on (a joint
  // made by hand) leaves the gates empty, and apply() reads every joint in full.
  std::array<bool, kFapCount + 1> seen{};
  bool consistent = true;
  auto range = [&](int n, double low, double high) {
    if (n < 0 || n > kFapCount) return consistent = false;
    const auto u = static_cast<std::size_t>(n);
    if (seen[u] && (low_[u] != low || high_[u] != high)) consistent = false;
    seen[u] = true, low_[u] = low, high_[u] = high;
    return consistent;
  };
  for (const Joint& j : joints) {
    range(j.a, j.a_low, j.a_high), range(j.b, j.b_low, j.b_high);
    Gate g;
    g.fap = {static_cast<std::uint8_t>(j.a), static_cast<std::uint8_t>(j.b), 0};
    for (int q = 0; q < 4; ++q) {
      const float* stored = &j.reach[static_cast<std::size_t>(q * kAngles)];
      g.least[static_cast<std::size_t>(q)] = std::min(1.0f, *std::min_element(stored, stored + kAngles));
    }
    gates_.push_back(g);
  }
  for (const Triple& t : triples) {
    Gate g;
    for (std::size_t i = 0; i < 3; ++i) {
      range(t.fap[i], t.low[i], t.high[i]);
      g.fap[i] = static_cast<std::uint8_t>(t.fap[i]);
    }
    for (int o = 0; o < 8; ++o) {
      const float* stored = &t.reach[static_cast<std::size_t>(o * kDirections)];
      g.least[static_cast<std::size_t>(o)] = *std::min_element(stored, stored + kDirections);
    }
    gates_.push_back(g);
  }
  if (!consistent) gates_.clear();
}

Rule as_displacement(const Rule& rule, const Mesh& neutral, double low, double high) {
  if (rule.kind == RuleKind::displacement) return rule;
  Rule out;
  out.fap = rule.fap;
  out.kind = RuleKind::displacement;
  out.stage = rule.stage;
  out.vertices = rule.vertices;
  out.low = rule.low;
  out.high = rule.high;
  // Its borders, every one when they are few, else about kMaxIntervals of them evenly picked (0 and
  // the outer ones always): an eyelid's turn is tabulated in up to thousands of steps.
  constexpr std::size_t kMaxIntervals = 64;
  const std::size_t step = std::max<std::size_t>(1, rule.borders.size() / kMaxIntervals);
  const auto zero = static_cast<std::size_t>(std::find(rule.borders.begin(), rule.borders.end(), 0.0f) -
                                             rule.borders.begin());
  std::vector<std::size_t> picked;  // the rule's index of each border kept
  for (std::size_t j = 0; j < rule.borders.size(); ++j)
    if (j % step == zero % step || j == 0 || j + 1 == rule.borders.size()) {
      out.borders.push_back(rule.borders[j]);
      picked.push_back(j);
    }
  // Only the intervals that meet [low, high] (0 among their borders; at least one interval): the
  // outer ones kept extend beyond, as a rule's do, where nothing reads them.
  const std::size_t zero_out = zero_of(out.borders);
  std::size_t first_border = 0, last_border = out.borders.size() - 1;
  while (first_border < zero_out && out.borders[first_border + 1] <= low) ++first_border;
  while (last_border > zero_out && out.borders[last_border - 1] >= high) --last_border;
  if (last_border == first_border) last_border + 1 < out.borders.size() ? ++last_border : --first_border;
  out.borders.erase(out.borders.begin() + static_cast<std::ptrdiff_t>(last_border) + 1, out.borders.end());
  out.borders.erase(out.borders.begin(), out.borders.begin() + static_cast<std::ptrdiff_t>(first_border));
  picked.erase(picked.begin() + static_cast<std::ptrdiff_t>(last_border) + 1, picked.end());
  picked.erase(picked.begin(), picked.begin() + static_cast<std::ptrdiff_t>(first_border));
  const int K = out.intervals();
  out.table.assign(rule.vertices.size() * static_cast<std::size_t>(K) * 3, 0.0f);
  // Each vertex's angle at each border, and the chord between its places at an interval's ends.
  std::vector<double> coverage(static_cast<std::size_t>(rule.intervals()));
  const Eigen::Vector3d axis = rule.axis.cast<double>().normalized(), pivot = rule.pivot.cast<double>();
  std::vector<std::vector<double>> angle(out.borders.size(), std::vector<double>(rule.vertices.size()));
  for (std::size_t j = 0; j < out.borders.size(); ++j) {
    // A border's value covers the intervals between it and 0 only: the others add nothing. Above
    // 0 each covers the intervals of the border before it and more, summed in the same order: the
    // angle there goes on from the angle at the border before.
    const int at = static_cast<int>(picked[j]), zero_at = static_cast<int>(zero);
    const bool onward = at > zero_at && j > 0 && static_cast<int>(picked[j - 1]) >= zero_at;
    if (!onward) interval_coverage(rule, out.borders[j], coverage);
    const int first = onward ? static_cast<int>(picked[j - 1]) : std::min(at, zero_at),
              last = std::min(std::max(at, zero_at), rule.intervals());
    for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
      double a = onward ? angle[j - 1][i] : 0.0;
      for (int k = first; k < last; ++k) {
        const double covered = onward ? double(rule.borders[static_cast<std::size_t>(k) + 1]) -
                                            rule.borders[static_cast<std::size_t>(k)]
                                      : coverage[static_cast<std::size_t>(k)];
        a += covered * rule.entry(i, k, 0);
      }
      angle[j][i] = a;
    }
  }
  for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
    const Eigen::Vector3d p = neutral.V.row(rule.vertices[i]).transpose() - pivot;
    Eigen::Vector3d from = Eigen::AngleAxisd(angle[0][i], axis) * p;  // its place at each border, once
    for (int k = 0; k < K; ++k) {
      const auto ku = static_cast<std::size_t>(k);
      const Eigen::Vector3d to = Eigen::AngleAxisd(angle[ku + 1][i], axis) * p;
      const double width = out.borders[ku + 1] - out.borders[ku];
      if (width > 0) {
        const Eigen::Vector3d chord = (to - from) / width;
        for (int c = 0; c < 3; ++c)
          out.table[(i * static_cast<std::size_t>(K) + ku) * 3 + static_cast<std::size_t>(c)] =
              static_cast<float>(chord[c]);
      }
      from = to;
    }
  }
  return out;
}

RayPlan plan_ray(std::span<const Rule* const> rules, const std::vector<std::int32_t>* keep,
                 std::vector<std::int32_t>* index) {
  // Each mesh vertex's mark in `at` (-1 outside any call): kept, taken, then its place in the plan.
  constexpr std::int32_t kKept = -2, kTaken = -3;
  std::vector<std::int32_t> local;
  std::vector<std::int32_t>& at = index ? *index : local;
  std::int32_t most = -1;
  for (const Rule* r : rules)
    for (std::int32_t v : r->vertices) most = std::max(most, v);
  if (keep)
    for (std::int32_t v : *keep) most = std::max(most, v);
  if (at.size() < static_cast<std::size_t>(most + 1)) at.resize(static_cast<std::size_t>(most + 1), -1);
  if (keep)
    for (std::int32_t v : *keep) at[static_cast<std::size_t>(v)] = kKept;
  RayPlan plan;
  for (const Rule* r : rules)
    for (std::int32_t v : r->vertices)
      if (std::int32_t& a = at[static_cast<std::size_t>(v)]; keep ? a == kKept : a == -1) {
        a = kTaken;
        plan.vertices.push_back(v);
      }
  std::sort(plan.vertices.begin(), plan.vertices.end());
  for (std::size_t j = 0; j < plan.vertices.size(); ++j)
    at[static_cast<std::size_t>(plan.vertices[j])] = static_cast<std::int32_t>(j);
  plan.places.resize(rules.size());
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const Rule& r = *rules[i];
    for (std::size_t q = 0; q < r.vertices.size(); ++q)
      if (const std::int32_t j = at[static_cast<std::size_t>(r.vertices[q])]; j >= 0)
        plan.places[i].emplace_back(q, static_cast<std::size_t>(j));
  }
  for (std::int32_t v : plan.vertices) at[static_cast<std::size_t>(v)] = -1;
  if (keep)
    for (std::int32_t v : *keep) at[static_cast<std::size_t>(v)] = -1;
  return plan;
}

Rule along_ray(std::span<const Rule* const> rules, std::span<const double> rates,
               const std::vector<std::int32_t>* keep) {
  return along_ray(rules, rates, plan_ray(rules, keep));
}

Rule along_ray(std::span<const Rule* const> rules, std::span<const double> rates, const RayPlan& plan) {
  Rule out;
  out.kind = RuleKind::displacement;
  out.stage = RuleStage::local;
  // Where any rule's value crosses one of its borders.
  std::vector<double> t{0.0, 1.0};
  for (std::size_t i = 0; i < rules.size(); ++i)
    if (rates[i] != 0)
      for (float b : rules[i]->borders)
        if (const double x = b / rates[i]; x > 0 && x < 1) t.push_back(x);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  out.borders.assign(t.begin(), t.end());
  out.vertices = plan.vertices;
  const std::size_t K = t.size() - 1;
  out.table.assign(out.vertices.size() * K * 3, 0.0f);
  std::vector<int> interval_of(K);
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const Rule& r = *rules[i];
    // The rule's interval at each of the ray's (the ray's borders include the rule's).
    for (std::size_t k = 0; k < K; ++k) {
      const double value = rates[i] * 0.5 * (t[k] + t[k + 1]);
      interval_of[k] = std::clamp(
          static_cast<int>(std::upper_bound(r.borders.begin(), r.borders.end(), value) - r.borders.begin()) -
              1,
          0, r.intervals() - 1);
    }
    const double rate = rates[i];
    const std::size_t stride = r.vertex_stride();
    for (const auto& [q, at] : plan.places[i]) {
      float* row = &out.table[at * K * 3];
      if (r.separable()) {
        for (std::size_t k = 0; k < K; ++k)
          for (int c = 0; c < 3; ++c)
            row[k * 3 + static_cast<std::size_t>(c)] +=
                static_cast<float>(rate * r.entry(q, interval_of[k], c));
        continue;
      }
      const float* entries = r.table.data() + q * stride;  // the vertex's entries, 3 an interval
      for (std::size_t k = 0; k < K; ++k) {
        const float* e = entries + static_cast<std::size_t>(interval_of[k]) * 3;
        row[k * 3] += static_cast<float>(rate * e[0]);
        row[k * 3 + 1] += static_cast<float>(rate * e[1]);
        row[k * 3 + 2] += static_cast<float>(rate * e[2]);
      }
    }
  }
  out.low = 0;
  out.high = 1;
  return out;
}

JointLimits make_joint_limits(const std::vector<Rule>& rules, const FoldCertifier& certifier) {
  JointLimits out;
  const Mesh& mesh = certifier.mesh();
  const VertexFaces vf = vertex_faces(mesh);
  // Per FAP: its rule as a displacement (one rule a FAP; a turn as the path through its tabulated
  // angles), but the head's, and the faces it moves.
  std::vector<Rule> moved;
  moved.reserve(rules.size());
  for (const Rule& r : rules)
    if (r.stage != RuleStage::head)
      moved.push_back(as_displacement(r, mesh, working_range(r.fap).low, working_range(r.fap).high));
  std::array<const Rule*, kFapCount + 1> of{};
  for (const Rule& r : moved) of[static_cast<std::size_t>(r.fap)] = &r;
  std::array<std::vector<int>, kFapCount + 1> faces;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const Rule* r = of[static_cast<std::size_t>(n)];
    if (!r) continue;
    auto& f = faces[static_cast<std::size_t>(n)];
    for (int v : r->vertices)
      for (int x : vf.of(v)) f.push_back(x);
    std::sort(f.begin(), f.end());
    f.erase(std::unique(f.begin(), f.end()), f.end());
  }
  auto end_of = [&](int n, bool positive) {
    const WorkingRange& w = working_range(n);
    return positive ? w.high : w.low;
  };
  // Per FAP, per face it moves (parallel to faces[n]) and side (low, high): the face's bounds over
  // that side of the working range (FaceBound). A joint's ray reads a face only where these leave
  // it room to fold, whatever the ray (below).
  std::array<std::vector<std::array<FaceBound, 2>>, kFapCount + 1> bounds;
  {
    std::vector<int> slot(static_cast<std::size_t>(mesh.V.rows()), -1);
    for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
      const Rule* r = of[static_cast<std::size_t>(n)];
      if (!r) continue;
      for (std::size_t i = 0; i < r->vertices.size(); ++i)
        slot[static_cast<std::size_t>(r->vertices[i])] = int(i);
      auto& b = bounds[static_cast<std::size_t>(n)];
      for (int f : faces[static_cast<std::size_t>(n)]) {
        const std::array<int, 3> s{slot[static_cast<std::size_t>(mesh.F(f, 0))],
                                   slot[static_cast<std::size_t>(mesh.F(f, 1))],
                                   slot[static_cast<std::size_t>(mesh.F(f, 2))]};
        b.push_back(
            {face_bound(*r, mesh, f, s, end_of(n, false)), face_bound(*r, mesh, f, s, end_of(n, true))});
      }
      for (int v : r->vertices) slot[static_cast<std::size_t>(v)] = -1;
    }
  }
  const std::size_t nf = static_cast<std::size_t>(mesh.F.rows());
  // What FAPs can fold together and not fewer of them: the faces all of them move; and the
  // vertices the ray must move, those of the faces two edge-rings out: the neighbour test reads
  // the common faces' neighbours, and each of those its own neighbours' normals (a ray that moved
  // only the common faces' vertices left that ring at neutral, a crease that folded nothing in the
  // animator but drew the pair back: the upper lid with the mid brow at 9% of their range).
  const SoundMesh& sound = certifier.sound();
  std::vector<int> common, scratch;
  std::vector<std::int32_t> keep;
  RayPlan plan;
  std::vector<char> kept(static_cast<std::size_t>(mesh.V.rows()), 0);                 // plan_for's scratch
  std::vector<std::int32_t> plan_index(static_cast<std::size_t>(mesh.V.rows()), -1);  // plan_ray's
  std::array<const Rule*, 3> rs{};
  // A pair's rays are read by the neighbour test too (the two rings); a triple's by the area
  // alone, which reads the common faces' vertices only.
  // Per FAP of the joint being read, its bounds of each face in `ring` (nullptr: the FAP moves none of
  // its vertices), ring listing the common faces (a triple) or those and two rings of their
  // neighbours (a pair: the faces the neighbour test reads and their neighbours, whose turns it
  // reads); ring_index: a face's place in ring (-1: none).
  std::vector<int> ring, tested_all;
  std::array<std::vector<const std::array<FaceBound, 2>*>, 3> ring_bounds;
  std::vector<int> ring_index(nf, -1);
  std::vector<int> common_at;  // each common face's place in ring
  bool planned = false;
  int narrowed = -1;  // the quadrant or octant `narrow` last read, in this joint
  auto gather = [&](std::span<const int> faps) {
    common = faces[static_cast<std::size_t>(faps[0])];
    for (std::size_t i = 1; i < faps.size(); ++i) {
      const auto& fi = faces[static_cast<std::size_t>(faps[i])];
      scratch.clear();
      std::set_intersection(common.begin(), common.end(), fi.begin(), fi.end(), std::back_inserter(scratch));
      common.swap(scratch);
    }
    for (int f : ring) ring_index[static_cast<std::size_t>(f)] = -1;
    tested_all = faps.size() == 2 ? sound.with_neighbours(common) : std::vector<int>{};
    ring = faps.size() == 2 ? sound.with_neighbours(tested_all) : common;
    for (std::size_t j = 0; j < ring.size(); ++j)
      ring_index[static_cast<std::size_t>(ring[j])] = static_cast<int>(j);
    common_at.clear();
    for (int f : common) common_at.push_back(ring_index[static_cast<std::size_t>(f)]);
    for (std::size_t i = 0; i < faps.size(); ++i) {
      const auto n = static_cast<std::size_t>(faps[i]);
      rs[i] = of[n];
      // Both lists sorted: one walk.
      auto& out = ring_bounds[i];
      out.assign(ring.size(), nullptr);
      const auto& list = faces[n];
      for (std::size_t j = 0, k = 0; j < ring.size() && k < list.size();) {
        if (ring[j] == list[k])
          out[j++] = &bounds[n][k++];
        else
          ring[j] < list[k] ? ++j : ++k;
      }
    }
    planned = false;
    narrowed = -1;
    return !common.empty();
  };
  // The ray's plan, made for the first ray of a joint that the bounds leave a face to read.
  auto plan_for = [&](std::span<const int> faps) {
    if (planned) return;
    keep.clear();
    for (int f : ring)
      for (int k = 0; k < 3; ++k)
        if (char& seen = kept[static_cast<std::size_t>(mesh.F(f, k))]; !seen) {
          seen = 1;
          keep.push_back(mesh.F(f, k));
        }
    for (std::int32_t v : keep) kept[static_cast<std::size_t>(v)] = 0;
    plan = plan_ray(std::span<const Rule* const>(rs.data(), faps.size()), &keep, &plan_index);
    planned = true;
  };
  // The faces of a quadrant or octant (each FAP's side: bit i of `sides` set for the high side of
  // FAP i) that the bounds leave room to fold, whatever the values in it: those its rays must read.
  // The area: the neutral area plus each FAP's least change of it alone, less the cross terms'
  // largest size, above the margin leaves none. The neighbour test (pairs): each face's normal
  // turns from its neutral one by at most asin(|change of E1 x E2| / |E1 x E2|), that change at
  // most |E1| G2 + G1 |E2| + G1 G2 with G1, G2 the FAPs' largest changes of the edges summed; a face
  // whose neighbours' normals, each that far turned and it as well, cannot oppose its own cannot
  // fold by the test (FoldCertifier::keeps_neighbours). Both hold with room far above rounding
  // (kBoundSlack): a face they leave out is one the ray would pass.
  const double margin = FoldOptions{}.margin;
  std::vector<int> area_faces, tested_faces;
  std::vector<double> turn(nf, 0.0);  // per face: the bound on its normal's turn (0 but in ring)
  bool cut = false;                   // whether `part` is the plan's part for the quadrant or octant narrowed
  auto narrow = [&](std::size_t count, int sides) {
    if (sides == narrowed) return;
    narrowed = sides;
    cut = false;
    auto side = [&](std::size_t i) { return (sides >> i) & 1; };
    area_faces.clear();
    for (std::size_t c = 0; c < common.size(); ++c) {
      const int f = common[c];
      const double A0 = certifier.area0(f);
      if (!(A0 > 0)) continue;  // the certificate passes over a degenerate face
      const auto j = static_cast<std::size_t>(common_at[c]);
      std::array<const FaceBound*, 3> fb{};  // each FAP's bound of the face on its side
      for (std::size_t i = 0; i < count; ++i) fb[i] = &(*ring_bounds[i][j])[side(i)];
      double least = A0;
      for (std::size_t i = 0; i < count; ++i) least += fb[i]->drop;
      for (std::size_t i = 0; i < count; ++i)
        for (std::size_t k = 0; k < count; ++k)
          if (i != k) least -= fb[i]->t1 * fb[k]->t2;
      if (!(least > (margin + kBoundSlack) * A0)) area_faces.push_back(f);
    }
    tested_faces.clear();
    if (tested_all.empty()) return;
    for (std::size_t j = 0; j < ring.size(); ++j) {
      double G1 = 0, G2 = 0;
      for (std::size_t i = 0; i < count; ++i)
        if (const auto* b = ring_bounds[i][j]) G1 += (*b)[side(i)].c1, G2 += (*b)[side(i)].c2;
      turn[static_cast<std::size_t>(ring[j])] = certifier.turn_bound(ring[j], G1, G2);
    }
    for (int f : tested_all)
      if (!certifier.keeps_neighbours(f, turn)) tested_faces.push_back(f);
    for (int f : ring) turn[static_cast<std::size_t>(f)] = 0;
  };
  // The part of the joint's plan its quadrant's or octant's rays must move: the vertices of the
  // faces whose area they read and of those whose neighbour test they read and their neighbours.
  RayPlan part;
  std::vector<char> used(static_cast<std::size_t>(mesh.V.rows()), 0);
  std::vector<std::int32_t> part_at;  // each plan vertex's place in part (-1: none)
  auto cut_plan = [&] {
    if (cut) return;
    cut = true;
    const std::vector<int> read =
        tested_faces.empty() ? std::vector<int>{} : sound.with_neighbours(tested_faces);
    auto mark = [&](char to) {
      for (const std::vector<int>* list : {static_cast<const std::vector<int>*>(&area_faces), &read})
        for (int f : *list)
          for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(mesh.F(f, k))] = to;
    };
    mark(1);
    part.vertices.clear();
    part_at.assign(plan.vertices.size(), -1);
    for (std::size_t j = 0; j < plan.vertices.size(); ++j)
      if (used[static_cast<std::size_t>(plan.vertices[j])]) {
        part_at[j] = static_cast<std::int32_t>(part.vertices.size());
        part.vertices.push_back(plan.vertices[j]);
      }
    part.places.resize(plan.places.size());
    for (std::size_t i = 0; i < plan.places.size(); ++i) {
      part.places[i].clear();
      for (const auto& [q, at] : plan.places[i])
        if (part_at[at] >= 0) part.places[i].emplace_back(q, static_cast<std::size_t>(part_at[at]));
    }
    mark(0);
  };
  // How far out along the ray t * ends (t in [0, 1]) the FAPs' rules together keep those faces.
  auto reach = [&](std::span<const int> faps, std::span<const double> ends) {
    int sides = 0;
    for (std::size_t i = 0; i < faps.size(); ++i) sides |= (ends[i] > 0 ? 1 : 0) << i;
    narrow(faps.size(), sides);
    if (area_faces.empty() && tested_faces.empty()) return 1.0f;
    plan_for(faps);
    cut_plan();
    const Rule ray = along_ray(std::span<const Rule* const>(rs.data(), faps.size()), ends, part);
    FoldOptions options;
    // A pair's ray is a short path, and there are many: 4 samples of the neighbour test. A
    // triple's rays, four an octant, are read by the area alone.
    options.neighbour_samples = faps.size() == 2 ? 4 : 0;
    return static_cast<float>(
        std::clamp(certifier.certify(ray, area_faces, tested_faces, 0, 1, options).high, 0.0, 1.0));
  };

  std::array<std::array<bool, kFapCount + 1>, kFapCount + 1> meets{}, limited{};
  for (int a = kFirstLowLevelFap; a <= kFapCount; ++a)
    for (int b = a + 1; b <= kFapCount; ++b) {
      if (!of[std::size_t(a)] || !of[std::size_t(b)] || !meet(faces[std::size_t(a)], faces[std::size_t(b)]))
        continue;
      meets[std::size_t(a)][std::size_t(b)] = meets[std::size_t(b)][std::size_t(a)] = true;
      JointLimits::Joint j;
      j.a = a;
      j.b = b;
      j.a_low = end_of(a, false), j.a_high = end_of(a, true);
      j.b_low = end_of(b, false), j.b_high = end_of(b, true);
      bool any = false;
      const int faps[] = {a, b};
      gather(faps);
      for (int quadrant = 0; quadrant < 4; ++quadrant) {
        const double ea = end_of(a, quadrant & 2), eb = end_of(b, quadrant & 1);
        for (int i = 1; i <= JointLimits::kAngles; ++i) {
          const double theta = i * kStep, edge = 1 / std::max(std::cos(theta), std::sin(theta));
          const double ends[] = {edge * std::cos(theta) * ea, edge * std::sin(theta) * eb};
          const float f = ea != 0 && eb != 0 ? reach(faps, ends) : 1.0f;
          j.reach[static_cast<std::size_t>(quadrant * JointLimits::kAngles + i - 1)] = f;
          any = any || f < 1;
        }
      }
      if (any) {
        out.joints.push_back(j);
        limited[std::size_t(a)][std::size_t(b)] = limited[std::size_t(b)][std::size_t(a)] = true;
      }
    }
  // Triples that all meet with at least two of their pairs limited (a brow's inner raise with both
  // squeezes: the squeezes alone stay sound where all three turn a face between the brows), along
  // each octant's kTripleDirections.
  for (int a = kFirstLowLevelFap; a <= kFapCount; ++a)
    for (int b = a + 1; b <= kFapCount; ++b) {
      if (!meets[std::size_t(a)][std::size_t(b)]) continue;
      for (int c = b + 1; c <= kFapCount; ++c) {
        if (!meets[std::size_t(a)][std::size_t(c)] || !meets[std::size_t(b)][std::size_t(c)] ||
            limited[std::size_t(a)][std::size_t(b)] + limited[std::size_t(a)][std::size_t(c)] +
                    limited[std::size_t(b)][std::size_t(c)] <
                2)
          continue;
        JointLimits::Triple t;
        t.fap = {a, b, c};
        for (std::size_t i = 0; i < 3; ++i)
          t.low[i] = end_of(t.fap[i], false), t.high[i] = end_of(t.fap[i], true);
        if (!gather(t.fap)) continue;
        bool any = false;
        for (int octant = 0; octant < 8; ++octant)
          for (int k = 0; k < JointLimits::kDirections; ++k) {
            const auto& e = kTripleDirections[std::size_t(k)];
            const double ends[] = {e[0] * end_of(a, octant & 4), e[1] * end_of(b, octant & 2),
                                   e[2] * end_of(c, octant & 1)};
            const float f = ends[0] != 0 && ends[1] != 0 && ends[2] != 0 ? reach(t.fap, ends) : 1.0f;
            t.reach[std::size_t(octant * JointLimits::kDirections + k)] = f;
            any = any || f < 1;
          }
        if (any) out.triples.push_back(t);
      }
    }
  out.index();
  return out;
}

}  // namespace fae
