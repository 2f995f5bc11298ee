#include "fae/rule_generation.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>

#include "fae/mesh_topology.hpp"
#include "fae/movement.hpp"
#include "fae/semantics.hpp"
#include "fae/weighting.hpp"

namespace fae {
namespace {

bool is_head_rotation(int fap) { return fap_info(fap).feature_point == FeaturePointId{7, 1}; }

// The domain is exactly one rigid body: it moves as a whole.
bool is_rigid_body(const FaceModel& model, const std::vector<int>& domain) {
  for (const RigidPart& b : model.rigid_parts)
    if (b.rigid && b.vertices == domain) return true;
  return false;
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
  if (r.table.size() != r.vertices.size() * static_cast<std::size_t>(r.intervals() * r.entry_size()))
    return bad("table size does not match vertices x intervals");
  for (float t : r.table)
    if (!std::isfinite(t)) return bad("a table entry is not finite");
  for (int v : r.vertices)
    if (v < 0 || static_cast<std::size_t>(v) >= vertex_count)
      return bad(fmt::format("vertex {} out of range", v));
  if (r.kind == RuleKind::rotation && !(r.axis.allFinite() && r.axis.norm() > 0.5f && r.pivot.allFinite()))
    return bad("rotation axis or pivot not valid");
  return {};
}

}  // namespace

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
  for (std::size_t i = 0; i < domain.size(); ++i) {
    const double t = std::clamp((model.mesh.V(domain[i], 1) - low) / (top - low), 0.0, 1.0);
    w[i] = static_cast<float>(t * t * (3 - 2 * t));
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

  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    if (!s.defined || s.domain.empty()) continue;
    const FapInfo& info = fap_info(n);
    const int fp_vertex = model.vertex_of(info.feature_point);
    if (fp_vertex < 0)
      return make_error(ErrorCode::invalid_model, fmt::format("FAP {} {}: feature point {} is missing", n,
                                                              info.name, info.feature_point.str()));
    std::string movement_id = s.movement;
    if (auto it = options.movement.find(n); it != options.movement.end()) movement_id = it->second;
    if (movement_id.empty() && fap_rule(n)) movement_id = fap_rule(n)->movement;
    const std::string weighting_id = !options.weighting.empty() ? options.weighting
                                     : !s.weighting.empty()     ? s.weighting
                                                                : kDefaultWeighting;

    // Weights: the weighting plugin's, 1 for a rigid body, the neck fall-off for the head.
    std::vector<float> weights(s.domain.size(), 1.0f);
    if (is_head_rotation(n)) {
      weights = neck_falloff(model, s.domain);
    } else if (!is_rigid_body(model, s.domain)) {
      auto& w = weightings[weighting_id];
      if (!w) {
        auto created = registry.create<Weighting>(weighting_id);
        if (!created) return created.error().with_context(fmt::format("FAP {} {}", n, info.name));
        w = std::move(*created);
      }
      const WeightingInput in{model.mesh, adjacency, n, fp_vertex, s.domain, s.bounds, s.params};
      if (auto r = w->compute(in, weights); !r)
        return r.error().with_context(fmt::format("FAP {} {}: weighting {}", n, info.name, weighting_id));
    }
    // Bodies the FAP carries move with it in full.
    std::vector<int> domain = s.domain;
    for (const std::string& carried : s.carries) {
      const RigidPart* body = model.rigid_part(carried);
      if (!body) continue;
      for (int v : body->vertices)
        if (!std::binary_search(s.domain.begin(), s.domain.end(), v)) {
          domain.push_back(v);
          weights.push_back(1.0f);
        }
    }

    auto& m = movements[movement_id];
    if (!m) {
      auto created = registry.create<Movement>(movement_id);
      if (!created) return created.error().with_context(fmt::format("FAP {} {}", n, info.name));
      m = std::move(*created);
    }
    const MovementInput in{model,
                           adjacency,
                           *fapu,
                           info,
                           model.mesh.V.row(fp_vertex).transpose(),
                           movement_pivot(model, n, movement_id),
                           domain,
                           weights,
                           s.params};
    auto rule = m->generate(in);
    if (!rule)
      return rule.error().with_context(fmt::format("FAP {} {}: movement {}", n, info.name, movement_id));
    rule->fap = n;
    if (auto ok = check_rule(*rule, n, movement_id, set.vertex_count); !ok) return ok.error();
    rules.push_back(std::move(*rule));
    ++set.count[static_cast<std::size_t>(n)];
  }
  std::stable_sort(rules.begin(), rules.end(),
                   [](const Rule& a, const Rule& b) { return a.stage < b.stage; });
  set.rules = std::move(rules);
  (void)diagnostics;
  return set;
}

}  // namespace fae
