#include "fae/rig/rig.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace fae {
namespace {

constexpr float kWeightOne = 1e-6f;    // a skin weight this near 0 or 1 is 0 or 1
constexpr double kMaxTurnStep = 0.02;  // radians: a turning rule is sampled at least this finely
constexpr int kMaxSamples = 8192;      // samples of one rule's value axis

// Values at the borders from slopes per interval (0 at the border 0): what a piecewise-linear law
// reaches at each border.
std::vector<double> at_borders(const std::vector<float>& borders, const std::vector<float>& slope) {
  const std::size_t K = borders.size() - 1;
  const std::size_t z =
      static_cast<std::size_t>(std::find(borders.begin(), borders.end(), 0.0f) - borders.begin());
  std::vector<double> at(K + 1, 0.0);
  for (std::size_t j = z + 1; j <= K; ++j)
    at[j] = at[j - 1] + double(borders[j] - borders[j - 1]) * slope[j - 1];
  for (std::size_t j = z; j-- > 0;) at[j] = at[j + 1] - double(borders[j + 1] - borders[j]) * slope[j];
  return at;
}

// Piecewise-linear law through (borders, at) evaluated at F, the outer pieces extended.
double law(const std::vector<float>& borders, const std::vector<float>& at, double F) {
  const std::size_t K = borders.size() - 1;
  std::size_t k = 0;
  if (F >= borders[K - 1])
    k = K - 1;
  else if (F > borders[0])
    k = static_cast<std::size_t>(std::upper_bound(borders.begin(), borders.end(), static_cast<float>(F)) -
                                 borders.begin()) -
        1;
  k = std::min(k, K - 1);
  const double b0 = borders[k], b1 = borders[k + 1];
  const double t = b1 > b0 ? (F - b0) / (b1 - b0) : 0.0;
  return at[k] + t * (double(at[k + 1]) - at[k]);
}

std::string joint_name(int fap) {
  if (fap == 3) return "jaw";
  if (fap == 23 || fap == 25) return "eye_l";
  if (fap == 24 || fap == 26) return "eye_r";
  return fap_info(fap).name;
}

// A group of turns the animator applies together: same vertices, pivot and weights.
struct Group {
  RuleStage stage;
  const std::vector<std::int32_t>* vertices;
  Eigen::Vector3f pivot;
  std::vector<float> scale;
  std::vector<RigJoint::Turn> turns;
};

// The path of every vertex of a rule that the rig shows as morph targets: positions relative to
// the neutral at sample values xs (containing 0; the rule's borders, turns sampled finer).
struct Path {
  std::vector<double> xs;
  std::vector<Eigen::Vector3d> at;  // xs.size() x vertices, sample-major
  std::size_t n = 0;
  std::size_t zero = 0;
};

Path sample(const Rule& r, const Mesh& neutral) {
  Path p;
  p.n = r.vertices.size();
  const int K = r.intervals();
  if (r.kind == RuleKind::displacement) {
    p.xs.assign(r.borders.begin(), r.borders.end());
  } else {
    // Per interval, as many steps as keep every vertex's turn below kMaxTurnStep a step.
    std::vector<int> steps(static_cast<std::size_t>(K), 1);
    long total = 0;
    for (int k = 0; k < K; ++k) {
      double most = 0;
      for (std::size_t i = 0; i < p.n; ++i) most = std::max(most, double(std::abs(r.entry(i, k, 0))));
      const double turn = most * (double(r.borders[std::size_t(k) + 1]) - r.borders[std::size_t(k)]);
      steps[std::size_t(k)] = std::max(1, static_cast<int>(std::ceil(turn / kMaxTurnStep)));
      total += steps[std::size_t(k)];
    }
    const double thin = total > kMaxSamples ? double(kMaxSamples) / double(total) : 1.0;
    p.xs.push_back(r.borders[0]);
    for (int k = 0; k < K; ++k) {
      const int s = std::max(1, static_cast<int>(steps[std::size_t(k)] * thin));
      const double a = r.borders[std::size_t(k)], b = r.borders[std::size_t(k) + 1];
      for (int j = 1; j <= s; ++j) p.xs.push_back(j == s ? b : a + (b - a) * j / s);
    }
  }
  p.zero = static_cast<std::size_t>(std::find(p.xs.begin(), p.xs.end(), 0.0) - p.xs.begin());
  p.at.resize(p.xs.size() * p.n);
  std::vector<double> coverage(static_cast<std::size_t>(K));
  for (std::size_t j = 0; j < p.xs.size(); ++j) {
    interval_coverage(r, p.xs[j], coverage);
    // The intervals between the value and 0 (the others cover nothing).
    int first = 0, last = K;
    while (first < K && coverage[std::size_t(first)] == 0) ++first;
    while (last > first && coverage[std::size_t(last - 1)] == 0) --last;
    for (std::size_t i = 0; i < p.n; ++i) {
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      if (r.kind == RuleKind::displacement) {
        for (int k = first; k < last; ++k)
          if (coverage[std::size_t(k)] != 0)
            d += coverage[std::size_t(k)] *
                 Eigen::Vector3d(r.entry(i, k, 0), r.entry(i, k, 1), r.entry(i, k, 2));
      } else {
        double angle = 0;
        for (int k = first; k < last; ++k) angle += coverage[std::size_t(k)] * r.entry(i, k, 0);
        const Eigen::Vector3d arm = neutral.V.row(r.vertices[i]).transpose() - r.pivot.cast<double>();
        d = Eigen::AngleAxisd(angle, r.axis.cast<double>().normalized()) * arm - arm;
      }
      p.at[j * p.n + i] = d;
    }
  }
  return p;
}

// The chord from sample a to b keeps every vertex within tol of its path at the samples between.
bool chord_fits(const Path& p, std::size_t a, std::size_t b, double tol) {
  for (std::size_t j = std::min(a, b) + 1; j < std::max(a, b); ++j) {
    const double t = (p.xs[j] - p.xs[a]) / (p.xs[b] - p.xs[a]);
    for (std::size_t i = 0; i < p.n; ++i) {
      const Eigen::Vector3d chord = p.at[a * p.n + i] + t * (p.at[b * p.n + i] - p.at[a * p.n + i]);
      if ((chord - p.at[j * p.n + i]).squaredNorm() > tol * tol) return false;
    }
  }
  return true;
}

// The rule as targets: its path cut at as few samples as keep chords within tol, from 0 outward,
// the outer intervals kept apart (they extend without bound).
void add_targets(const Rule& r, const Mesh& neutral, double tol, std::vector<RigTarget>& out) {
  const Path p = sample(r, neutral);
  const std::size_t last = p.xs.size() - 1;
  std::vector<std::size_t> cuts{p.zero};
  for (std::size_t a = p.zero; a < last;) {  // upward
    std::size_t b = a + 1;
    if (a + 1 < last)
      while (b + 1 < last && chord_fits(p, a, b + 1, tol)) ++b;
    cuts.push_back(b);
    a = b;
  }
  for (std::size_t a = p.zero; a > 0;) {  // downward
    std::size_t b = a - 1;
    if (a > 1)
      while (b > 1 && chord_fits(p, a, b - 1, tol)) --b;
    cuts.push_back(b);
    a = b;
  }
  std::sort(cuts.begin(), cuts.end());
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    const std::size_t a = cuts[c], b = cuts[c + 1];
    RigTarget t;
    t.fap = r.fap;
    t.from = static_cast<float>(p.xs[a]);
    t.to = static_cast<float>(p.xs[b]);
    t.open_below = a == 0;
    t.open_above = b == last;
    const double width = p.xs[b] - p.xs[a];
    std::vector<std::pair<std::uint32_t, Eigen::Vector3f>> moved;
    for (std::size_t i = 0; i < p.n; ++i) {
      const Eigen::Vector3f d = ((p.at[b * p.n + i] - p.at[a * p.n + i]) / width).cast<float>();
      if (d != Eigen::Vector3f::Zero()) moved.emplace_back(static_cast<std::uint32_t>(r.vertices[i]), d);
    }
    if (moved.empty()) continue;
    std::sort(moved.begin(), moved.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    for (const auto& [v, d] : moved) {
      t.vertices.push_back(v);
      t.delta.insert(t.delta.end(), {d.x(), d.y(), d.z()});
    }
    out.push_back(std::move(t));
  }
}

}  // namespace

double rig_target_weight(const RigTarget& t, double F) {
  const double inf = std::numeric_limits<double>::infinity();
  const double a = t.open_below ? -inf : t.from, b = t.open_above ? inf : t.to;
  if (F > 0) return std::max(0.0, std::min(F, b) - std::max(0.0, a));
  if (F < 0) return -std::max(0.0, std::min(0.0, b) - std::max(F, a));
  return 0;
}

Eigen::Quaternionf RigJoint::rotation(const FapValues& values) const {
  Eigen::Quaternionf q = Eigen::Quaternionf::Identity();
  for (const Turn& t : turns) {
    const double F = values[static_cast<std::size_t>(t.fap)];
    if (F == 0) continue;
    q = Eigen::Quaternionf(Eigen::AngleAxisf(static_cast<float>(law(t.borders, t.angles, F)), t.axis)) * q;
  }
  return q.normalized();
}

FapValues Rig::adjusted(const FapValues& sent) const {
  FapValues v = sent;
  joint_limits.apply(v);
  lid_contact.apply(v);
  return v;
}

void Rig::pose(const FapValues& values, std::span<float> weights,
               std::span<Eigen::Quaternionf> rotations) const {
  for (std::size_t t = 0; t < targets.size(); ++t)
    weights[t] =
        static_cast<float>(rig_target_weight(targets[t], values[static_cast<std::size_t>(targets[t].fap)]));
  for (std::size_t j = 0; j < joints.size(); ++j) rotations[j] = joints[j].rotation(values);
}

Expected<Rig> make_rig(const Mesh& neutral, const RuleSet& rules, const RigOptions& options) {
  Rig rig;
  const std::size_t nv = static_cast<std::size_t>(neutral.vertex_count());
  if (rules.vertex_count != nv)
    return make_error(
        ErrorCode::invalid_argument,
        fmt::format("rig: the rules are for {} vertices, the mesh has {}", rules.vertex_count, nv));
  const double height = nv ? neutral.V.col(1).maxCoeff() - neutral.V.col(1).minCoeff() : 0.0;
  rig.tolerance = static_cast<float>(options.tolerance * height);
  rig.fapu = rules.fapu;
  rig.joint_limits = rules.joints;
  rig.lid_contact = rules.lid_contact;
  if (!rules.lip_contact.empty())
    rig.notes.push_back(
        "lip and eyeball contact (the lips meeting, not crossing; the lids sliding over the eyeballs) are "
        "corrections per frame: a stream written on the rig (fae decode, fae view) carries them as targets "
        "of its own; an engine posing the rig from FAP values alone has none, and there the lips may cross "
        "and a lid dip into an eyeball");

  // Turns of the rigid parts and the head become joints; the rest, targets.
  std::vector<Group> groups;
  for (const Rule& r : rules.rules) {
    std::vector<float> profile, scale;
    if (r.stage == RuleStage::local || !turn_profile(r, profile, scale)) {
      if (r.stage != RuleStage::local)
        return make_error(
            ErrorCode::unsupported,
            fmt::format("rig: FAP {} ({}) turns its vertices by angle laws that are not one law "
                        "times a weight each; a joint cannot carry it",
                        r.fap, fap_info(r.fap).name));
      add_targets(r, neutral, rig.tolerance, rig.targets);
      continue;
    }
    for (std::size_t i = 0; i < scale.size(); ++i) {
      if (scale[i] < -kWeightOne || scale[i] > 1 + kWeightOne)
        return make_error(ErrorCode::unsupported,
                          fmt::format("rig: FAP {} ({}) turns vertex {} by {} times its angle; a skin weight "
                                      "must lie in [0, 1]",
                                      r.fap, fap_info(r.fap).name, r.vertices[i], scale[i]));
      scale[i] = std::clamp(scale[i], 0.0f, 1.0f);
    }
    RigJoint::Turn turn;
    turn.fap = r.fap;
    turn.axis = r.axis.normalized();
    turn.borders = r.borders;
    const std::vector<double> at = at_borders(r.borders, profile);
    turn.angles.assign(at.begin(), at.end());
    auto same = [&](const Group& g) {
      return g.stage == r.stage && *g.vertices == r.vertices && (g.pivot - r.pivot).norm() < 1e-6f &&
             g.scale == scale;
    };
    const auto g = std::find_if(groups.begin(), groups.end(), same);
    if (g != groups.end()) {
      g->turns.push_back(std::move(turn));
    } else {
      groups.push_back({r.stage, &r.vertices, r.pivot, std::move(scale), {}});
      groups.back().turns.push_back(std::move(turn));
    }
  }
  std::stable_sort(rig.targets.begin(), rig.targets.end(), [](const RigTarget& a, const RigTarget& b) {
    return a.fap != b.fap ? a.fap < b.fap : std::abs(a.from + a.to) < std::abs(b.from + b.to);
  });
  for (std::size_t t = 0, n = 1; t < rig.targets.size(); ++t, ++n) {
    if (t == 0 || rig.targets[t].fap != rig.targets[t - 1].fap) n = 1;
    const int fap = rig.targets[t].fap;
    rig.targets[t].name =
        fmt::format("fap{}_{}", fap, fap_info(fap).name) + (n > 1 ? fmt::format("_{}", n) : "");
  }

  // The skeleton: the root, the head, the rigid parts' joints under it.
  rig.joints.push_back({"root", -1, Eigen::Vector3f::Zero(), {}});
  std::vector<float> head(nv, 0.0f);
  int head_joint = -1;
  for (const Group& g : groups) {
    if (g.stage != RuleStage::head) continue;
    if (head_joint >= 0)
      return make_error(ErrorCode::unsupported,
                        "rig: the head stage turns two sets of vertices; one head joint "
                        "cannot carry both");
    head_joint = static_cast<int>(rig.joints.size());
    rig.joints.push_back({"head", 0, g.pivot, g.turns});
    for (std::size_t i = 0; i < g.vertices->size(); ++i) head[std::size_t((*g.vertices)[i])] = g.scale[i];
  }
  std::vector<int> part(nv, -1);  // the rigid joint of each vertex
  std::vector<float> part_weight(nv, 0.0f);
  std::vector<int> free_copy;  // per rigid joint: its copy under the root (-1: none yet)
  for (const Group& g : groups) {
    if (g.stage == RuleStage::head) continue;
    const int j = static_cast<int>(rig.joints.size());
    rig.joints.push_back(
        {joint_name(g.turns.front().fap), head_joint >= 0 ? head_joint : 0, g.pivot, g.turns});
    for (std::size_t i = 0; i < g.vertices->size(); ++i) {
      const auto v = static_cast<std::size_t>((*g.vertices)[i]);
      if (g.scale[i] == 0) continue;
      if (part[v] >= 0)
        return make_error(
            ErrorCode::unsupported,
            fmt::format("rig: vertex {} is turned by two rigid parts (joints {} and {}); a skin "
                        "cannot chain them",
                        v, rig.joints[std::size_t(part[v])].name, rig.joints[std::size_t(j)].name));
      part[v] = j;
      part_weight[v] = g.scale[i];
    }
  }
  free_copy.assign(rig.joints.size(), -1);

  rig.skin_joints.assign(nv, {0, 0, 0, 0});
  rig.skin_weights.assign(nv, {1, 0, 0, 0});
  for (std::size_t v = 0; v < nv; ++v) {
    const float h = head_joint >= 0 ? head[v] : 0.0f;
    const float s = part[v] >= 0 ? part_weight[v] : 0.0f;
    std::array<std::pair<int, float>, 4> in{};
    int n = 0;
    auto add = [&](int joint, float w) {
      if (w > 0) in[std::size_t(n++)] = {joint, w};
    };
    if (part[v] >= 0 && h < 1 && head_joint >= 0) {  // turned by the part but only partly by the head
      int& copy = free_copy[std::size_t(part[v])];
      if (copy < 0) {
        RigJoint c = rig.joints[std::size_t(part[v])];
        c.name += "_unheaded";
        c.parent = 0;
        copy = static_cast<int>(rig.joints.size());
        rig.joints.push_back(std::move(c));
      }
      add(copy, (1 - h) * s);
    }
    if (part[v] >= 0) add(part[v], head_joint >= 0 ? h * s : s);
    if (head_joint >= 0) add(head_joint, h * (1 - s));
    add(0, head_joint >= 0 ? (1 - h) * (1 - s) : 1 - s);
    // The largest takes what rounding leaves, so that the four sum to 1 in float.
    for (int k = 1; k < n; ++k)  // largest first
      for (int m = k; m > 0 && in[std::size_t(m)].second > in[std::size_t(m - 1)].second; --m)
        std::swap(in[std::size_t(m)], in[std::size_t(m - 1)]);
    float rest = 1;
    for (int k = 1; k < n; ++k) rest -= in[std::size_t(k)].second;
    in[0].second = rest;
    for (int k = 0; k < 4; ++k) {
      rig.skin_joints[v][std::size_t(k)] = static_cast<std::uint16_t>(k < n ? in[std::size_t(k)].first : 0);
      rig.skin_weights[v][std::size_t(k)] = k < n ? in[std::size_t(k)].second : 0.0f;
    }
  }
  return rig;
}

}  // namespace fae
