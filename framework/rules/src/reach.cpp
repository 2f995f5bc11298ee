#include "fae/rules/reach.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

namespace fae {
namespace {

// A face within this fraction of its area of the target is met, and a raise smaller than this
// is not made: far above rounding, so that a head and its mirror image (whose coordinates round
// differently) get mirror-image weights.
constexpr double kTolerance = 1e-6;
// A displacement path whose pieces meet at a cosine below this (turning by more than about half a
// degree, or back) is read where it turns too (reach_ends).
constexpr double kPathStraight = 0.99995;

}  // namespace

Eigen::Vector3d ReachEnd::effect(const Eigen::Vector3d& p) const {
  if (!rotation) return displacement;
  return angle * axis.cross(p - pivot);  // the turn's first order: rigid turns keep their area
}

std::vector<ReachEnd> reach_ends(const Rule& rule, int feature_vertex, const Eigen::Vector3d& feature_point,
                                 double low, double high) {
  std::vector<ReachEnd> ends;
  const auto it = std::find(rule.vertices.begin(), rule.vertices.end(), feature_vertex);
  if (it == rule.vertices.end()) return ends;
  const std::size_t i = static_cast<std::size_t>(it - rule.vertices.begin());
  std::vector<double> coverage(static_cast<std::size_t>(rule.intervals()));
  auto moved = [&](double value) -> Eigen::Vector3d {
    return rule_effect(rule, feature_vertex, feature_point, value) - feature_point;
  };
  for (double value : {low, high}) {
    if (value == 0) continue;
    ReachEnd e;
    if (rule.kind == RuleKind::displacement) {
      e.displacement = moved(value);
      // Where the feature point's path turns on the way there (a surface-following slide: up
      // the brow and back over the ridge), the places it turns at: with every vertex moving by
      // its weight times the point's displacement, a face's area is affine in that displacement,
      // so along a path straight between borders it is least at a border or at the end, and a
      // face can fold on the way while it is sound at the end.
      std::vector<double> inside;  // the borders between 0 and the end, outward
      for (float b : rule.borders)
        if (b * value > 0 && std::abs(b) < std::abs(value)) inside.push_back(b);
      if (value < 0) std::reverse(inside.begin(), inside.end());
      Eigen::Vector3d before = Eigen::Vector3d::Zero(),
                      at = inside.empty() ? e.displacement : moved(inside[0]);
      for (std::size_t j = 0; j < inside.size(); ++j) {
        const Eigen::Vector3d next = j + 1 < inside.size() ? moved(inside[j + 1]) : e.displacement;
        const Eigen::Vector3d in = at - before, out = next - at;
        if (in.dot(out) < kPathStraight * in.norm() * out.norm()) {  // turned, or turned back
          ReachEnd turn;
          turn.displacement = at;
          ends.push_back(turn);
          before = at;
        }
        at = next;
      }
    } else {
      interval_coverage(rule, value, coverage);
      e.rotation = true;
      e.axis = rule.axis.cast<double>().normalized();
      e.pivot = rule.pivot.cast<double>();
      for (int k = 0; k < rule.intervals(); ++k)
        e.angle += coverage[static_cast<std::size_t>(k)] * rule.entry(i, k, 0);
    }
    ends.push_back(e);
  }
  return ends;
}

ReachMesh::ReachMesh(const Mesh& neutral)
    : mesh_(neutral), faces_(vertex_faces(neutral)), adjacency_(vertex_adjacency(neutral)) {
  const auto nf = static_cast<std::size_t>(neutral.F.rows());
  normal_.resize(nf);
  area_.resize(nf);
  for (std::size_t f = 0; f < nf; ++f) {
    const Eigen::Index r = static_cast<Eigen::Index>(f);
    const Eigen::Vector3d a = neutral.V.row(neutral.F(r, 0)), b = neutral.V.row(neutral.F(r, 1)),
                          c = neutral.V.row(neutral.F(r, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    area_[f] = n.norm();
    normal_[f] = area_[f] > 0 ? Eigen::Vector3d(n / area_[f]) : Eigen::Vector3d::Zero();
  }
  slot_.assign(static_cast<std::size_t>(neutral.V.rows()), -1);
  face_stamp_.assign(nf, 0);
  vertex_mark_.assign(static_cast<std::size_t>(neutral.V.rows()), 0);
}

ReachReport ReachMesh::reach(std::span<const ReachEnd> ends, const ReachRegion& region,
                             const ReachOptions& options, std::vector<int>& domain,
                             std::vector<float>& weights) const {
  ReachReport report;
  if (ends.empty() || domain.empty()) return report;
  std::vector<double> w(weights.begin(), weights.end());
  std::vector<char> raised(domain.size(), 0);
  for (std::size_t i = 0; i < domain.size(); ++i)
    slot_[static_cast<std::size_t>(domain[i])] = static_cast<int>(i);
  const std::size_t first_new = domain.size();
  auto weight_of = [&](int v) {
    const int s = slot_[static_cast<std::size_t>(v)];
    return s < 0 ? 0.0 : w[static_cast<std::size_t>(s)];
  };
  auto may_move = [&](int v) {
    if (slot_[static_cast<std::size_t>(v)] >= 0) return true;
    if (region.blocked[static_cast<std::size_t>(v)]) return false;
    if ((mesh_.V.row(v).transpose() - region.centre).norm() > region.radius) return false;
    return !std::binary_search(region.excluded.begin(), region.excluded.end(), v);
  };
  const double margin = options.margin, strain = options.strain;
  std::vector<int> frontier, faces;
  std::vector<std::pair<int, double>> demand;
  // Vertex v's weight raised to `to`, v joining the domain if it is not in it.
  auto raise = [&](int v, double to) {
    int s = slot_[static_cast<std::size_t>(v)];
    if (s < 0) {
      s = static_cast<int>(domain.size());
      slot_[static_cast<std::size_t>(v)] = s;
      domain.push_back(v);
      w.push_back(0);
      raised.push_back(1);
      ++report.added;
    } else if (!raised[static_cast<std::size_t>(s)]) {
      raised[static_cast<std::size_t>(s)] = 1;
      ++report.raised;
    }
    w[static_cast<std::size_t>(s)] = to;
  };
  // Smoothed first: each vertex that may move raised to the mean of its neighbours' weights, where
  // that is more, `smooth` times over (the vertices that move and those beside them, each once).
  std::vector<int> near;
  std::vector<std::pair<int, double>> up;
  for (int pass = 0; pass < options.smooth; ++pass) {
    near.clear();
    for (std::size_t i = 0; i < domain.size(); ++i) {
      if (!(w[i] > 0)) continue;
      for (int q : adjacency_.of(domain[i]))
        if (!vertex_mark_[static_cast<std::size_t>(q)]) {
          vertex_mark_[static_cast<std::size_t>(q)] = 1;
          near.push_back(q);
        }
    }
    for (int v : near) vertex_mark_[static_cast<std::size_t>(v)] = 0;
    up.clear();
    for (int v : near) {
      const auto around = adjacency_.of(v);
      if (around.empty() || !may_move(v)) continue;
      double mean = 0;
      for (int q : around) mean += weight_of(q);
      mean /= static_cast<double>(around.size());
      if (mean > weight_of(v) + kTolerance) up.emplace_back(v, mean);
    }
    for (const auto& [v, to] : up) raise(v, to);
  }
  // The faces are read first around every vertex that moves.
  for (std::size_t i = 0; i < domain.size(); ++i)
    if (w[i] > 0) frontier.push_back(domain[i]);

  // Each face around `from` that falls short at an end: the raise it asks for, or unmet.
  auto examine = [&](const std::vector<int>& from, bool record) {
    // The stamp counts on across calls: a face stamped by an earlier call is not taken as seen.
    if (++stamp_ == std::numeric_limits<int>::max()) {
      std::fill(face_stamp_.begin(), face_stamp_.end(), 0);
      stamp_ = 1;
    }
    const int stamp = stamp_;
    faces.clear();
    for (int v : from)
      for (int f : faces_.of(v))
        if (face_stamp_[static_cast<std::size_t>(f)] != stamp) {
          face_stamp_[static_cast<std::size_t>(f)] = stamp;
          faces.push_back(f);
        }
    int unmet = 0;
    for (int f : faces) {
      const double area = area_[static_cast<std::size_t>(f)];
      if (!(area > 0)) continue;
      const Eigen::Vector3d& n0 = normal_[static_cast<std::size_t>(f)];
      std::array<int, 3> v{};
      std::array<Eigen::Vector3d, 3> P;
      std::array<double, 3> wk{};
      for (int k = 0; k < 3; ++k) {
        v[static_cast<std::size_t>(k)] = mesh_.F(f, k);
        P[static_cast<std::size_t>(k)] = mesh_.V.row(mesh_.F(f, k)).transpose();
        wk[static_cast<std::size_t>(k)] = weight_of(mesh_.F(f, k));
      }
      const Eigen::Vector3d E1 = P[1] - P[0], E2 = P[2] - P[0];
      for (const ReachEnd& e : ends) {
        const Eigen::Vector3d D0 = e.effect(P[0]), D1 = e.effect(P[1]), D2 = e.effect(P[2]);
        // Stretch: an edge whose ends' weights differ by dw moves its ends apart by dw |D| at
        // most (a translation; a turn about as much), so dw <= strain |E| / |D| keeps it within
        // 1 + strain of its length whichever way the skin is pulled. The lower end is raised to
        // meet it, never above the higher.
        if (strain > 0) {
          const std::array<double, 3> moved{D0.norm(), D1.norm(), D2.norm()};
          for (int k = 0; k < 3; ++k) {
            const auto a = static_cast<std::size_t>(k), b = static_cast<std::size_t>((k + 1) % 3);
            const std::size_t hi = wk[a] >= wk[b] ? a : b, lo = hi == a ? b : a;
            const double reach = std::max(moved[a], moved[b]);
            if (!(reach > 0)) continue;
            const double floor = wk[hi] - strain * (P[a] - P[b]).norm() / reach;
            if (wk[lo] >= floor - kTolerance) continue;
            if (!may_move(v[lo])) {
              ++unmet;
              continue;
            }
            if (record) demand.emplace_back(v[lo], floor);
          }
        }
        const std::array<double, 3> g{-n0.dot(E1.cross(D0) + D0.cross(E2)), n0.dot(D1.cross(E2)),
                                      n0.dot(E1.cross(D2))};
        const double A = area + wk[0] * g[0] + wk[1] * g[1] + wk[2] * g[2], target = margin * area;
        if (A >= target - kTolerance * area) continue;  // met, to well above rounding
        // The least raise (in the sum of squares) of the vertices that help, that meets the face:
        // each raised in proportion to its g, but none above the face's highest weight (the
        // vertex that pushes): a raise past it would push the skin beyond in turn, and the
        // weights would ratchet up to 1 across the whole region. A helper the cap stops is held
        // there and the rest raised further. Raising every helper to the highest weight meets a
        // translated face (its vertices then move alike, and the others can only help less).
        // A face no raise can meet (a vertex it needs may not move) is left as it is: raising the
        // others would only move the fold.
        const double cap = std::max({wk[0], wk[1], wk[2]});
        std::array<double, 3> to = wk;
        std::array<bool, 3> free{};
        double most = A;
        bool blocked = false;
        for (int k = 0; k < 3; ++k) {
          const auto ku = static_cast<std::size_t>(k);
          if (!(g[ku] > 0 && wk[ku] < cap - kTolerance)) continue;
          free[ku] = may_move(v[ku]);
          blocked = blocked || !free[ku];
          if (free[ku]) most += (cap - wk[ku]) * g[ku];
        }
        if (most < target - kTolerance * area) {
          ++unmet;
          if (blocked) continue;
          // Short even with every helper at the cap (a turn, whose vertices move unlike): as
          // near as the cap allows, and again once the vertex that pushes is raised.
          for (int k = 0; k < 3; ++k)
            if (record && free[static_cast<std::size_t>(k)]) demand.emplace_back(v[k], std::min(1.0, cap));
          continue;
        }
        double need = target - A;
        if (options.common_level) {
          // The least level that meets the face with every helper below it raised to it: the
          // helpers in increasing weight, the level rising through them (a helper is free only
          // where its g is positive, and the cap meets the face: found within it).
          std::array<std::size_t, 3> order{0, 1, 2};
          std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return wk[a] < wk[b]; });
          double level = 0, slope = 0, gained = 0;
          for (std::size_t k : order) {
            if (!free[k]) continue;
            if (slope > 0) {
              const double step = slope * (wk[k] - level);
              if (gained + step >= need) break;
              gained += step;
            }
            level = wk[k];
            slope += g[k];
          }
          level = std::min(cap, level + (need - gained) / slope);
          for (std::size_t k = 0; k < 3; ++k)
            if (free[k] && wk[k] < level) to[k] = level;
          need = 0;
        }
        for (int round = 0; round < 4 && need > 0; ++round) {
          double gg = 0;
          for (int k = 0; k < 3; ++k)
            if (free[static_cast<std::size_t>(k)])
              gg += g[static_cast<std::size_t>(k)] * g[static_cast<std::size_t>(k)];
          if (!(gg > 0)) break;
          const double t = need / gg;
          bool capped = false;
          for (int k = 0; k < 3; ++k) {
            const auto ku = static_cast<std::size_t>(k);
            if (free[ku] && to[ku] + t * g[ku] > cap - kTolerance) {
              need -= (cap - to[ku]) * g[ku];
              to[ku] = cap;
              free[ku] = false;
              capped = true;
            }
          }
          if (capped) continue;
          for (int k = 0; k < 3; ++k)
            if (free[static_cast<std::size_t>(k)])
              to[static_cast<std::size_t>(k)] += t * g[static_cast<std::size_t>(k)];
          need = 0;
        }
        if (record)
          for (int k = 0; k < 3; ++k) {
            const auto ku = static_cast<std::size_t>(k);
            if (to[ku] > wk[ku]) demand.emplace_back(v[ku], std::min(1.0, to[ku]));
          }
      }
    }
    return unmet;
  };

  while (!frontier.empty() && report.rounds < options.max_rounds) {
    ++report.rounds;
    demand.clear();
    examine(frontier, true);
    std::sort(demand.begin(), demand.end());
    frontier.clear();
    for (std::size_t j = 0; j < demand.size();) {
      const int v = demand[j].first;
      double need = 0;
      for (; j < demand.size() && demand[j].first == v; ++j) need = std::max(need, demand[j].second);
      if (need <= weight_of(v) + kTolerance) continue;
      raise(v, need);
      frontier.push_back(v);
    }
  }
  report.unmet = examine(domain, false);

  // New vertices in increasing order, after the given domain.
  std::vector<std::size_t> order(domain.size() - first_new);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = first_new + i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return domain[a] < domain[b]; });
  std::vector<int> new_vertices;
  std::vector<double> new_weights;
  for (std::size_t i : order) new_vertices.push_back(domain[i]), new_weights.push_back(w[i]);
  for (int v : domain) slot_[static_cast<std::size_t>(v)] = -1;
  domain.resize(first_new);
  w.resize(first_new);
  domain.insert(domain.end(), new_vertices.begin(), new_vertices.end());
  w.insert(w.end(), new_weights.begin(), new_weights.end());
  weights.resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) weights[i] = static_cast<float>(std::min(w[i], 1.0));
  return report;
}

}  // namespace fae
