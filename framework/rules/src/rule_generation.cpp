#include "fae/rules/rule_generation.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <span>

#include "fae/core/working_range.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/model/semantics.hpp"
#include "fae/rules/fold_certificate.hpp"
#include "fae/rules/movement.hpp"
#include "fae/rules/reach.hpp"
#include "fae/rules/weight_families.hpp"
#include "fae/rules/weighting.hpp"

namespace fae {
namespace {

// A side's own weights (weights raised for one end of the working range alone) keep every edge
// within 1 + this of its length there: without it, weights raised only for a brow's raise leave
// the skin beside the feature point at 0 and stretch the edge between them to 6 times its length
// (the suites' bound is 5 times: docs/conformance.md).
constexpr double kOwnSideStrain = 2;

// A FAP alone stretches no edge past 1 + kAloneStrainBar of its length at its working range's
// ends (the suites' sweeps allow 1 + 4: docs/conformance.md). Where the reach's weights do (a
// weighting whose fall-off ends abruptly where its domain does: raised_cosine's inner brow at the
// midline), the weights are raised again from the weighting's with the strain limit
// kAloneStrainLimit. Not a limit for every FAP: wider fall-offs overlap more, and FAPs sent
// together then fold more often (docs/weighting.md, "Reach").
constexpr double kAloneStrainBar = 3.75;
constexpr double kAloneStrainLimit = 3.5;

// A FAP's side still short of its working range after the common levels tries them once more with
// the weights smoothed this many times first (ReachOptions::smooth).
constexpr int kLevelSmooth = 30;

// The largest stretch, |E| / |E0| - 1, of an edge with an end among the rule's vertices when the
// rule alone runs at value F; slot: per mesh vertex -1 (scratch, left so).
double alone_strain(const Rule& rule, const Mesh& mesh, const VertexAdjacency& adjacency, double F,
                    std::vector<int>& slot) {
  std::vector<double> coverage(static_cast<std::size_t>(rule.intervals()));
  interval_coverage(rule, F, coverage);
  std::vector<Eigen::Vector3d> posed(rule.vertices.size());
  for (std::size_t i = 0; i < rule.vertices.size(); ++i) {
    posed[i] = rule_place(rule, i, mesh.V.row(rule.vertices[i]).transpose(), coverage);
    slot[static_cast<std::size_t>(rule.vertices[i])] = static_cast<int>(i);
  }
  double worst = 0;
  for (std::size_t i = 0; i < rule.vertices.size(); ++i)
    for (int u : adjacency.of(rule.vertices[i])) {
      const double l0 = (mesh.V.row(u) - mesh.V.row(rule.vertices[i])).norm();
      const int j = slot[static_cast<std::size_t>(u)];
      const Eigen::Vector3d q =
          j >= 0 ? posed[static_cast<std::size_t>(j)] : Eigen::Vector3d(mesh.V.row(u).transpose());
      if (l0 > 0) worst = std::max(worst, (q - posed[i]).norm() / l0 - 1);
    }
  for (int v : rule.vertices) slot[static_cast<std::size_t>(v)] = -1;
  return worst;
}

bool is_head_rotation(int fap) { return fap_info(fap).feature_point == FeaturePointId{7, 1}; }

// The domain is exactly one rigid body: it moves as a whole.
bool is_rigid_body(const FaceModel& model, const std::vector<int>& domain) {
  for (const RigidPart& b : model.rigid_parts)
    if (b.rigid && b.vertices == domain) return true;
  return false;
}

// A FAP that moves one side of the face along x (a brow's squeeze, a lip corner's stretch, a
// cheek's puff, a nostril's stretch) leaves the midline where it is: its weights fall smoothly
// to 0 at the midline (the x of 7.1, else 0) over half the feature point's distance from it.
// Two squeezes sent together then meet at the midline instead of crossing it.
void keep_midline(const FaceModel& model, int fap, int fp_vertex, const std::vector<int>& domain,
                  std::vector<float>& weights) {
  if (fap_info(fap).axis() != 0) return;
  const auto top = model.feature_point({7, 1});
  const double x0 = top ? top->x() : 0.0;
  const double side = model.mesh.V(fp_vertex, 0) - x0;
  if (side == 0) return;
  for (int v : domain)
    if ((model.mesh.V(v, 0) - x0) * side < 0) return;  // both sides: the FAP moves the midline too
  const double band = 0.5 * std::abs(side);
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const double t = std::min(1.0, std::abs(model.mesh.V(domain[i], 0) - x0) / band);
    weights[i] *= static_cast<float>(t * t * (3 - 2 * t));
  }
}

// The jaw carries the lower lip: between the mouth corners (2.4, 2.5) the domain's vertices
// from the inner lower lip (2.3) down to the chin's bottom (2.1) turn with the jaw in full over
// the middle quarter of the mouth, falling smoothly to the weighting's own weight at the corners,
// below the chin over half the mouth's width, and over a quarter of it toward the domain's border
// with skin above the lip line (where a mesh joins the lips short of the corners, the upper lip).
// The skin under the chin, the neck and a joined upper lip are not the jaw's: the band carried in
// full over the middle half of the mouth and down to the neck sheared the neck's and the lip's
// front faces past 75 degrees and held open_jaw at 0.65 of its working range on builtin:2000 and
// builtin:10000, and carried up to builtin:100000's joined lips folded them at 0.10 of it
// (docs/movements.md, "The jaw carries the lower lip").
void carry_lower_lip(const FaceModel& model, const std::vector<int>& domain, std::vector<float>& weights) {
  const auto l = model.feature_point({2, 4}), r = model.feature_point({2, 5}),
             lip = model.feature_point({2, 3}), chin = model.feature_point({2, 1});
  if (!l || !r || !lip) return;
  const double x0 = 0.5 * (l->x() + r->x()), half = 0.5 * std::abs(l->x() - r->x());
  if (!(half > 0)) return;
  const double top = lip->y() + 0.05 * half;
  const double bottom = chin && chin->y() < lip->y() ? chin->y() : -std::numeric_limits<double>::infinity();
  auto smooth = [](double t) { return t * t * (3 - 2 * t); };
  // The domain's border with the skin above the lip line: its vertices with an edge to one
  // outside it that lies above 2.3, those near enough to the band to fade it.
  const Mesh& mesh = model.mesh;
  const double fade = 0.5 * half;
  std::vector<char> in(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (int v : domain) in[static_cast<std::size_t>(v)] = 1;
  std::vector<int> border;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (in[static_cast<std::size_t>(a)] == in[static_cast<std::size_t>(b)]) continue;
      const int inside = in[static_cast<std::size_t>(a)] ? a : b, outside = a + b - inside;
      if (mesh.V(outside, 1) > lip->y() && mesh.V(inside, 1) < top + fade &&
          std::abs(mesh.V(inside, 0) - x0) < half + fade)
        border.push_back(inside);
    }
  std::sort(border.begin(), border.end());
  border.erase(std::unique(border.begin(), border.end()), border.end());
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const auto p = mesh.V.row(domain[i]);
    if (p.y() > top) continue;
    const double across = std::clamp((half - std::abs(p.x() - x0)) / (0.75 * half), 0.0, 1.0);
    const double down = std::clamp(1 - (bottom - p.y()) / half, 0.0, 1.0);
    double band = smooth(across) * smooth(down);
    if (!(band > weights[i])) continue;
    double nearest = fade;
    for (int v : border) nearest = std::min(nearest, (mesh.V.row(v) - p).norm());
    band *= smooth(nearest / fade);
    weights[i] = std::max(weights[i], static_cast<float>(band));
  }
}

// Appends to domain/weights the lid vertices (domains of the eye's lid FAPs, not already in
// the domain) an eyeball thrust carries, weighted by their distance from the ball's centre.
void add_lid_followers(const FaceModel& model, int fap, const std::vector<int>& ball,
                       std::vector<int>& domain, std::vector<float>& weights) {
  const RigidPart* body = nullptr;
  for (const RigidPart& b : model.rigid_parts)
    if (b.vertices == ball) body = &b;
  if (!body) return;
  const double radius = body_radius(model.mesh, *body);
  if (!(radius > 0)) return;
  std::vector<int> lids;
  for (int lid : eyeball_thrust_lids(fap))
    for (int v : model.fap[static_cast<std::size_t>(lid)].domain) lids.push_back(v);
  std::sort(lids.begin(), lids.end());
  lids.erase(std::unique(lids.begin(), lids.end()), lids.end());
  for (int v : lids) {
    if (std::find(domain.begin(), domain.end(), v) != domain.end()) continue;
    const double d = (model.mesh.V.row(v).transpose() - body->pivot).norm() / radius;
    const double t = std::clamp((3.0 - d) / 2.0, 0.0, 1.0);
    if (t <= 0) continue;
    domain.push_back(v);
    weights.push_back(static_cast<float>(t * t * (3 - 2 * t)));
  }
}

// The vertices a FAP's reach may not take across a hard contour: the other lip's domains for a lip
// FAP (the jaw and chin count as the lower lip), the eye's other lid for a lid, less the FAP's own
// domain.
std::vector<int> across_contour(const FaceModel& model, int fap) {
  static constexpr int kUpper[] = {4, 8, 9, 17, 51, 55, 56}, kLower[] = {3, 5, 10, 11, 16, 18, 52, 57, 58};
  static constexpr int kLids[][1] = {{21}, {22}, {19}, {20}};
  auto in = [](int n, std::span<const int> set) { return std::find(set.begin(), set.end(), n) != set.end(); };
  std::span<const int> others;
  if (in(fap, kUpper)) others = kLower;
  if (in(fap, kLower)) others = kUpper;
  if (fap >= 19 && fap <= 22) others = kLids[fap - 19];
  std::vector<int> out;
  for (int n : others)
    if (n != 3 && n != 18)  // the jaw and chin reach only below; their domains do not bound the upper lip
      for (int v : model.fap[static_cast<std::size_t>(n)].domain) out.push_back(v);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  const auto& own = model.fap[static_cast<std::size_t>(fap)].domain;
  std::vector<int> kept;
  std::set_difference(out.begin(), out.end(), own.begin(), own.end(), std::back_inserter(kept));
  return kept;
}

Expected<void> check_rule(const Rule& r, int fap, const std::string& movement, std::size_t vertex_count) {
  auto bad = [&](const std::string& what) {
    return make_error(ErrorCode::internal,
                      fmt::format("FAP {}: movement {} made a bad rule: {}", fap, movement, what));
  };
  if (r.borders.size() < 2) return bad("fewer than two borders");
  if (!std::is_sorted(r.borders.begin(), r.borders.end()) ||
      std::adjacent_find(r.borders.begin(), r.borders.end()) != r.borders.end())
    return bad("borders do not increase");
  if (std::find(r.borders.begin(), r.borders.end(), 0.0f) == r.borders.end()) return bad("0 is not a border");
  if (r.separable() && r.profile.size() != static_cast<std::size_t>(r.intervals()))
    return bad("the profile does not have one entry per interval");
  if (r.table.size() != r.vertices.size() * r.vertex_stride())
    return bad(r.separable() ? "table size does not match vertices"
                             : "table size does not match vertices x intervals");
  for (float t : r.table)
    if (!std::isfinite(t)) return bad("a table entry is not finite");
  for (float t : r.profile)
    if (!std::isfinite(t)) return bad("a profile entry is not finite");
  if (!(r.low <= 0 && r.high >= 0)) return bad("the exact range does not hold 0");
  for (int v : r.vertices)
    if (v < 0 || static_cast<std::size_t>(v) >= vertex_count)
      return bad(fmt::format("vertex {} out of range", v));
  if (r.kind == RuleKind::rotation && !(r.axis.allFinite() && r.axis.norm() > 0.5f && r.pivot.allFinite()))
    return bad("rotation axis or pivot not valid");
  return {};
}

}  // namespace

// An eyeball's radius in eye widths (corner to corner, about 30 mm for a 24 mm eyeball).
constexpr double kEyeballRadiusPerEyeWidth = 0.4;

Eigen::Vector3d movement_pivot(const FaceModel& model, int fap, const std::string& movement) {
  const FapInfo& info = fap_info(fap);
  const Eigen::Vector3d fp = model.feature_point(info.feature_point).value_or(Eigen::Vector3d::Zero());
  if (is_head_rotation(fap)) return fp;
  if (movement == "jaw") {
    const Params& p = model.fap[static_cast<std::size_t>(fap)].params;
    if (p.count("pivot_x") && p.count("pivot_y") && p.count("pivot_z"))
      return {p.at("pivot_x"), p.at("pivot_y"), p.at("pivot_z")};
    // The jaw turns near the ear lobes (the temporomandibular joint): between 10.7 and 10.8
    // when the model has them, else about the lower teeth's pivot.
    auto a = model.feature_point({10, 7}), b = model.feature_point({10, 8});
    if (a && b) return 0.5 * (*a + *b);
    if (const RigidPart* t = model.rigid_part("teeth_lower")) return t->pivot;
    return fp;
  }
  if (movement == "tongue_roll") {
    auto c = model.feature_point({6, 2}), l = model.feature_point({6, 3}), r = model.feature_point({6, 4});
    if (c && l && r) return {c->x(), 0.5 * (l->y() + r->y()), c->z()};
    return fp;
  }
  if (movement == "rotate_rigid" || movement == "rotate_weighted_x" || movement == "dilate_pupil") {
    // The eyeball nearest the feature point.
    const RigidPart* best = nullptr;
    for (const char* name : {"eye_l", "eye_r"})
      if (const RigidPart* e = model.rigid_part(name))
        if (!best || (e->pivot - fp).norm() < (best->pivot - fp).norm()) best = e;
    if (best) return best->pivot;
    // No eyeballs: behind the eye opening's centre by the radius an eyeball of its width would
    // have (0.4 of the corner-to-corner width).
    const bool left = fp.x() > 0;
    auto a = model.feature_point(left ? FeaturePointId{3, 7} : FeaturePointId{3, 8});
    auto b = model.feature_point(left ? FeaturePointId{3, 11} : FeaturePointId{3, 12});
    if (auto c = model.eye_opening_centre(left); c && a && b)
      return *c - Eigen::Vector3d(0, 0, kEyeballRadiusPerEyeWidth * (*a - *b).norm());
  }
  return fp;
}

std::vector<float> neck_falloff(const FaceModel& model, const std::vector<int>& domain) {
  std::vector<float> w(domain.size(), 1.0f);
  auto chin = model.feature_point({2, 1});
  if (!chin || domain.empty()) return w;
  double low = chin->y();
  for (int v : domain) low = std::min(low, model.mesh.V(v, 1));
  const double top = chin->y();
  if (top - low <= 0) return w;
  // Linear in height with its ends rounded over kNeckRounding of the length each (C1: the slope
  // rises from 0 and falls back to 0), so the steepest slope is 1/(1 - kNeckRounding) of the mean
  // where a smoothstep's is 1.5 of it: the neck's front and back, which a pitch or roll
  // compresses by the angle times their distance from the pivot times that slope, keep their
  // area over most of the working range (docs/movements.md, "The neck's fall-off").
  constexpr double d = kNeckRounding, k = 1 / (1 - d);
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const double t = std::clamp((model.mesh.V(domain[i], 1) - low) / (top - low), 0.0, 1.0);
    const double x = t < d       ? k * t * t / (2 * d)
                     : t > 1 - d ? 1 - k * (1 - t) * (1 - t) / (2 * d)
                                 : k * (t - d / 2);
    w[i] = static_cast<float>(x);
  }
  return w;
}

Expected<RuleSet> generate_rules(const FaceModel& model, const Registry& registry, const RuleOptions& options,
                                 Diagnostics& diagnostics) {
  RuleSet set;
  auto fapu = model.fapu();
  if (!fapu) return fapu.error();
  set.fapu = *fapu;
  set.vertex_count = static_cast<std::size_t>(model.mesh.V.rows());
  const VertexAdjacency adjacency = vertex_adjacency(model.mesh);
  std::map<std::string, std::unique_ptr<Movement>> movements;
  std::map<std::string, std::unique_ptr<Weighting>> weightings;
  std::vector<Rule> rules;

  auto movement_of = [&](int n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    std::string id = s.movement;
    if (auto it = options.movement.find(n); it != options.movement.end()) id = it->second;
    if (id.empty() && fap_rule(n)) id = fap_rule(n)->movement;
    return id;
  };
  auto movement = [&](int n, const std::string& id) -> Expected<Movement*> {
    auto& m = movements[id];
    if (!m) {
      auto created = registry.create<Movement>(id);
      if (!created) return created.error().with_context(fmt::format("FAP {} {}", n, fap_info(n).name));
      m = std::move(*created);
    }
    return m.get();
  };
  auto make_rule = [&](int n, const std::string& id, const std::vector<int>& domain,
                       const std::vector<float>& weights) -> Expected<Rule> {
    const FapInfo& info = fap_info(n);
    auto m = movement(n, id);
    if (!m) return m.error();
    const int fp_vertex = model.vertex_of(info.feature_point);
    const MovementInput in{model,
                           adjacency,
                           *fapu,
                           info,
                           model.mesh.V.row(fp_vertex).transpose(),
                           movement_pivot(model, n, id),
                           domain,
                           weights,
                           model.fap[static_cast<std::size_t>(n)].params};
    auto rule = (*m)->generate(in);
    if (!rule) return rule.error().with_context(fmt::format("FAP {} {}: movement {}", n, info.name, id));
    rule->fap = n;
    if (auto ok = check_rule(*rule, n, id, set.vertex_count); !ok) return ok.error();
    return rule;
  };

  // Where reach() may not take a FAP: the rigid parts, and across a hard contour.
  const ReachMesh reach_mesh(model.mesh);
  std::vector<char> on_body(set.vertex_count, 0);
  for (const RigidPart& b : model.rigid_parts)
    for (int v : b.vertices) on_body[static_cast<std::size_t>(v)] = 1;

  // Pass 1: every FAP's weights; families of FAPs share where their domains overlap; then each is
  // carried as far as its working range needs (fae/rules/reach.hpp).
  std::array<bool, kFapCount + 1> weighted{};
  std::array<std::vector<int>, kFapCount + 1> all_domains;
  std::array<std::vector<float>, kFapCount + 1> all_weights;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    if (!s.defined || s.domain.empty()) continue;
    const FapInfo& info = fap_info(n);
    const int fp_vertex = model.vertex_of(info.feature_point);
    if (fp_vertex < 0)
      return make_error(ErrorCode::invalid_model, fmt::format("FAP {} {}: feature point {} is missing", n,
                                                              info.name, info.feature_point.str()));
    const std::string weighting_id = !options.weighting.empty() ? options.weighting
                                     : !s.weighting.empty()     ? s.weighting
                                                                : kDefaultWeighting;

    // Weights: the weighting plugin's, 1 for a rigid body, the neck fall-off for the head.
    std::vector<int>& domain = all_domains[static_cast<std::size_t>(n)];
    std::vector<float>& weights = all_weights[static_cast<std::size_t>(n)];
    domain = s.domain;
    weights.assign(s.domain.size(), 1.0f);
    if (is_head_rotation(n) || is_rigid_body(model, s.domain)) {
      if (is_head_rotation(n)) weights = neck_falloff(model, s.domain);
      continue;
    }
    auto& w = weightings[weighting_id];
    if (!w) {
      auto created = registry.create<Weighting>(weighting_id);
      if (!created) return created.error().with_context(fmt::format("FAP {} {}", n, info.name));
      w = std::move(*created);
    }
    const WeightingInput in{model.mesh, adjacency, n, fp_vertex, s.domain, s.bounds, s.params};
    if (auto r = w->compute(in, weights); !r)
      return r.error().with_context(fmt::format("FAP {} {}: weighting {}", n, info.name, weighting_id));
    keep_midline(model, n, fp_vertex, s.domain, weights);
    if (n == 3) carry_lower_lip(model, s.domain, weights);
    weighted[static_cast<std::size_t>(n)] = true;
  }
  share_families(model, all_domains, all_weights);
  // Then each weighted FAP's weights raised until no face folds at its working range's ends:
  // the movement's whole effect there is read from the rule the weights make at its feature point.
  // `side` -1: the low end only, +1: the high end only (then with the strain limit kOwnSideStrain),
  // 0: both.
  // `how`: the strain limit (with `side`'s own, the least), common levels and smoothing.
  struct Raise {
    double strain = 0;
    bool common_level = false;
    int smooth = 0;
  };
  auto carry = [&](int n, const Rule& rule, const std::vector<int>& excluded, std::vector<int>& domain,
                   std::vector<float>& weights, int side, Raise how = {}) {
    const int fp_vertex = model.vertex_of(fap_info(n).feature_point);
    const Eigen::Vector3d fp = model.mesh.V.row(fp_vertex).transpose();
    const WorkingRange& range = working_range(n);
    const std::vector<ReachEnd> ends =
        reach_ends(rule, fp_vertex, fp, side > 0 ? 0.0 : std::max(range.low, double(rule.low)),
                   side < 0 ? 0.0 : std::min(range.high, double(rule.high)));
    const ReachRegion region{on_body, excluded, fp, max_reach_es(n) * fapu->es0};
    ReachOptions ro;
    ro.margin = options.reach_margin;
    ro.strain = options.reach_strain;
    if (side != 0) ro.strain = ro.strain > 0 ? std::min(ro.strain, kOwnSideStrain) : kOwnSideStrain;
    if (how.strain > 0) ro.strain = ro.strain > 0 ? std::min(ro.strain, how.strain) : how.strain;
    ro.common_level = how.common_level;
    ro.smooth = how.smooth;
    return reach_mesh.reach(ends, region, ro, domain, weights);
  };
  // Each side of a FAP's range may also carry weights of its own, raised for its end alone: a
  // brow raised only stretches the skin between it and the eye's corner, lowered it presses it
  // together and needs the corner to follow; weights raised for both ends carry the corner up
  // with the raised brow and fold the lids there. Where the rule of both ends' weights is not
  // certified over a side of the working range, pass 2 tries that side's own weights and keeps
  // those whose rule is certified further (fae/rules/rule.hpp, join_sides). Not for a separable
  // rule (the jaw: one law times one weight a vertex).
  // A non-separable weighted FAP's weights before the reach, the rule they make and the vertices
  // across its contour: where pass 2 starts a side's own weights from (empty domain: none).
  struct Unreached {
    std::vector<int> domain;
    std::vector<float> weights;
    Rule rule;
    std::vector<int> excluded;
  };
  std::array<Unreached, kFapCount + 1> unreached;
  for (int n = kFirstLowLevelFap; n <= kFapCount && options.reach; ++n) {
    const auto u = static_cast<std::size_t>(n);
    if (!weighted[u]) continue;
    std::vector<int>& domain = all_domains[u];
    std::vector<float>& weights = all_weights[u];
    auto first = make_rule(n, movement_of(n), domain, weights);
    if (!first) return first.error();
    std::vector<int> excluded = across_contour(model, n);
    const bool two_sided = !first->separable();
    std::vector<int> before_domain;
    std::vector<float> before_weights;
    if (two_sided) before_domain = domain, before_weights = weights;
    set.reach[u] = carry(n, *first, excluded, domain, weights, 0);
    // Kept for pass 2 without copying the rule or the contour: the reach has read them.
    if (two_sided)
      unreached[u] = {std::move(before_domain), std::move(before_weights), std::move(*first),
                      std::move(excluded)};
  }

  // Pass 2: each FAP's rule from its weighted domain.
  const FoldCertifier certifier(model.mesh);
  std::vector<int> strain_slot(set.vertex_count, -1);  // alone_strain's scratch
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    if (!s.defined || s.domain.empty()) continue;
    std::vector<int> domain = all_domains[static_cast<std::size_t>(n)];
    std::vector<float> weights = all_weights[static_cast<std::size_t>(n)];
    // Bodies the FAP carries move with it in full.
    auto add_carried = [&](std::vector<int>& d, std::vector<float>& w) {
      for (const std::string& carried : s.carries) {
        const RigidPart* body = model.rigid_part(carried);
        if (!body) continue;
        for (int v : body->vertices)
          if (!std::binary_search(s.domain.begin(), s.domain.end(), v)) {
            d.push_back(v);
            w.push_back(1.0f);
          }
      }
    };
    add_carried(domain, weights);
    // An eyeball thrust carries its lids: a lid vertex moves with the ball in full where it
    // lies on it and less further out, to nothing at 3 radii from its centre.
    const bool thrust = is_eyeball_thrust(n) && is_rigid_body(model, s.domain);
    if (thrust) add_lid_followers(model, n, s.domain, domain, weights);

    auto rule = make_rule(n, movement_of(n), domain, weights);
    if (!rule) return rule.error();
    if (thrust && options.reach) {
      // The lids a thrust carries are skin: their weights are carried as a weighted FAP's are.
      set.reach[static_cast<std::size_t>(n)] = carry(n, *rule, {}, domain, weights, 0);
      rule = make_rule(n, movement_of(n), domain, weights);
      if (!rule) return rule.error();
    }
    // Its certificate, searched over twice the working range.
    const WorkingRange& range = working_range(n);
    CertifiedRange& certified = set.certified[static_cast<std::size_t>(n)];
    certified = certifier.certify(*rule, 2 * range.low, 2 * range.high);
    const Unreached& start = unreached[static_cast<std::size_t>(n)];
    // The rule of other weights, the weighting's carried again (`side` and `how` as carry's), its
    // certificate and what the reach did.
    struct Weighed {
      Rule rule;
      CertifiedRange certified;
      ReachReport reach;
    };
    auto weigh = [&](int side, Raise how) -> Expected<Weighed> {
      std::vector<int> d = start.domain;
      std::vector<float> w = start.weights;
      const ReachReport reach = carry(n, start.rule, start.excluded, d, w, side, how);
      add_carried(d, w);
      auto r = make_rule(n, movement_of(n), d, w);
      if (!r) return r.error();
      if (r->separable() || r->kind != rule->kind)
        return make_error(ErrorCode::internal, fmt::format("FAP {}: its sides' rules cannot be joined", n));
      const CertifiedRange c = certifier.certify(*r, 2 * range.low, 2 * range.high);
      return Weighed{std::move(*r), c, reach};
    };
    if (!start.domain.empty() && (certified.low > range.low || certified.high < range.high)) {
      // Per side short of the working range, the rules of other weights in turn, each side's
      // taken where it is certified further: that side's own weights; both ends' weights raised
      // to common levels (the reach's least-squares raise can run a ridge of weight on to the edge
      // of the region on a fine mesh, where a common level widens the fall-off instead); and those
      // smoothed first (the neighbour test, which the reach does not read, holds a kinked
      // fall-off).
      std::array<Rule, 2> chosen{*rule, *rule};
      std::array<double, 2> reached{certified.low, certified.high};
      bool changed = false;
      // How far a side certified to `at` is short of its working range's end, a fraction of it.
      auto shortfall = [&](int side, double at) {
        const double end = side == 0 ? range.low : range.high;
        return end == 0 ? 0.0 : std::max(0.0, (end - at) / end);
      };
      // A side's rule taken where it is certified further by more than `gain` of the end (and,
      // `within_bar`, stretches no edge past the sweeps' bar there).
      auto take = [&](int side, const Rule& r, const CertifiedRange& c, double gain, bool within_bar) {
        const auto u = static_cast<std::size_t>(side);
        const double at = side == 0 ? c.low : c.high;
        if (!(shortfall(side, at) < shortfall(side, reached[u]) - gain)) return;
        if (within_bar) {
          const double end = side == 0 ? std::max(range.low, c.low) : std::min(range.high, c.high);
          if (end != 0 && alone_strain(r, model.mesh, adjacency, end, strain_slot) > kAloneStrainBar) return;
        }
        chosen[u] = r;
        reached[u] = at;
        changed = true;
      };
      for (int side = 0; side < 2; ++side) {
        if (shortfall(side, reached[static_cast<std::size_t>(side)]) == 0) continue;
        auto own = weigh(side == 0 ? -1 : 1, {});
        if (!own) return own.error();
        take(side, own->rule, own->certified, 0, false);
      }
      // Both ends' weights raised to common levels with the strain limit, then the same smoothed
      // first: each where a side is still short by more than a thousandth of its end, taken where
      // it gains more than that (a wider fall-off overlaps more with the FAPs sent with it: not
      // for a hair's gain; docs/weighting.md).
      constexpr double kLevelGain = 1e-3;
      for (const int smooth : {0, kLevelSmooth}) {
        if (!(shortfall(0, reached[0]) > kLevelGain || shortfall(1, reached[1]) > kLevelGain)) break;
        auto level = weigh(0, {.strain = kAloneStrainLimit, .common_level = true, .smooth = smooth});
        if (!level) return level.error();
        for (int side = 0; side < 2; ++side) take(side, level->rule, level->certified, kLevelGain, true);
      }
      if (changed) {
        *rule = join_sides(chosen[0], chosen[1]);
        certified = certifier.certify(*rule, 2 * range.low, 2 * range.high);
      }
    }
    // Edges a FAP alone stretches past the bar at its working range's ends (as far as its
    // certificate lets it go): its weights raised again with the strain limit, kept where that
    // rule is exact as far into the working range on both sides; else, on each side over the
    // bar, that side of it where it is as exact there (the other side carried further by other
    // weights).
    if (!start.domain.empty() && options.reach) {
      const std::array<double, 2> ends{std::max(range.low, certified.low),
                                       std::min(range.high, certified.high)};
      std::array<bool, 2> over{};
      for (std::size_t k = 0; k < 2; ++k)
        over[k] = ends[k] != 0 &&
                  alone_strain(*rule, model.mesh, adjacency, ends[k], strain_slot) > kAloneStrainBar;
      if (over[0] || over[1]) {
        auto held = weigh(0, {.strain = kAloneStrainLimit});
        if (!held) return held.error();
        const CertifiedRange& c = held->certified;
        // (As exact: as far into the working range, to a thousandth of its end.)
        const std::array<bool, 2> exact{std::max(range.low, c.low) <= ends[0] - 1e-3 * range.low,
                                        std::min(range.high, c.high) >= ends[1] - 1e-3 * range.high};
        if (exact[0] && exact[1]) {
          *rule = std::move(held->rule);
          certified = c;
          set.reach[static_cast<std::size_t>(n)] = held->reach;
        } else if ((over[0] && exact[0]) || (over[1] && exact[1])) {
          *rule =
              join_sides(over[0] && exact[0] ? held->rule : *rule, over[1] && exact[1] ? held->rule : *rule);
          certified = certifier.certify(*rule, 2 * range.low, 2 * range.high);
        }
      }
    }
    rules.push_back(std::move(*rule));
    ++set.count[static_cast<std::size_t>(n)];
  }
  // Each rule holds where its certificate ends: exact up to there, no face past the certificate's
  // margin on either side. Where the reach carried the weights (every FAP, on most heads) that is
  // beyond the working range; where it could not, the FAP is held inside it (reported by
  // RuleSet::certified). A FAP and its mirror hold at the same values (the nearer of their ends, the
  // mirror's turned by its sign), so that the two sides of a face move alike.
  for (Rule& r : rules) {
    const CertifiedRange& c = set.certified[static_cast<std::size_t>(r.fap)];
    double low = c.low, high = c.high;
    const FapMirror m = fap_mirror(r.fap);
    if (m.fap != 0 && set.count[static_cast<std::size_t>(m.fap)] > 0) {
      const CertifiedRange& o = set.certified[static_cast<std::size_t>(m.fap)];
      const double a = m.sign * o.low, b = m.sign * o.high;
      low = std::max(low, std::min(a, b));
      high = std::min(high, std::max(a, b));
    }
    hold_outside(r, static_cast<float>(low), static_cast<float>(high));
  }
  std::stable_sort(rules.begin(), rules.end(),
                   [](const Rule& a, const Rule& b) { return a.stage < b.stage; });
  set.rules = std::move(rules);
  set.joints = make_joint_limits(set.rules, certifier);
  if (options.lip_contact) set.lip_contact = make_lip_contact(model);
  if (options.lid_contact) {
    set.lid_contact = make_lid_contact(model);
    for (LidContact::Eye& e : set.lid_contact.eyes) {
      const auto top = exact_range(set.rules, e.top), bottom = exact_range(set.rules, e.bottom);
      e.top_low = top[0], e.top_high = top[1];
      e.bottom_low = bottom[0], e.bottom_high = bottom[1];
    }
  }
  (void)diagnostics;
  return set;
}

}  // namespace fae
