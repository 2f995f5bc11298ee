#include "fae/model/model_check.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <map>

#include "fae/mesh/mesh_check.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/model/semantics.hpp"

namespace fae {
namespace {

// Number of pieces the vertex set falls into through mesh edges between its vertices.
int pieces_of(const VertexAdjacency& adjacency, const std::vector<int>& vertices, std::size_t vertex_count) {
  std::vector<char> in(vertex_count, 0), seen(vertex_count, 0);
  for (int v : vertices) in[static_cast<std::size_t>(v)] = 1;
  int pieces = 0;
  std::vector<int> stack;
  for (int v : vertices) {
    if (seen[static_cast<std::size_t>(v)]) continue;
    ++pieces;
    stack.push_back(v);
    seen[static_cast<std::size_t>(v)] = 1;
    while (!stack.empty()) {
      const int u = stack.back();
      stack.pop_back();
      for (int w : adjacency.of(u))
        if (in[static_cast<std::size_t>(w)] && !seen[static_cast<std::size_t>(w)]) {
          seen[static_cast<std::size_t>(w)] = 1;
          stack.push_back(w);
        }
    }
  }
  return pieces;
}

// Whether the faces with all their vertices in the set form a closed surface.
bool closed_body(const Mesh& mesh, const std::vector<int>& vertices, int* open_edges) {
  std::vector<char> in(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (int v : vertices) in[static_cast<std::size_t>(v)] = 1;
  std::map<std::pair<int, int>, int> edges;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    if (!(in[static_cast<std::size_t>(mesh.F(f, 0))] && in[static_cast<std::size_t>(mesh.F(f, 1))] &&
          in[static_cast<std::size_t>(mesh.F(f, 2))]))
      continue;
    for (int k = 0; k < 3; ++k) {
      int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (a > b) std::swap(a, b);
      ++edges[{a, b}];
    }
  }
  *open_edges = 0;
  for (const auto& [e, n] : edges) *open_edges += n != 2;
  return !edges.empty() && *open_edges == 0;
}

}  // namespace

std::vector<ProportionRange> human_fapu_ranges() {
  return {{"ES0/MW0", 1.0, 1.55}, {"ENS0/MNS0", 1.6, 3.2}, {"IRISD0/ES0", 0.14, 0.24}};
}

bool ModelReport::ok() const { return failures() == 0; }
int ModelReport::failures() const {
  return static_cast<int>(
      std::count_if(checks.begin(), checks.end(), [](const ModelCheck& c) { return !c.ok; }));
}

ModelReport check_model(const FaceModel& model) {
  ModelReport r;
  const Mesh& mesh = model.mesh;
  auto add = [&](bool ok, std::string name, std::string detail) {
    r.checks.push_back({ok, std::move(name), std::move(detail)});
  };

  const MeshCheckReport mc = check_mesh(mesh);
  {
    int errors = 0, warnings = 0;
    for (const auto& p : mc.problems) (p.severity == Severity::error ? errors : warnings)++;
    add(!mc.has_errors(), "mesh",
        fmt::format("{} vertices, {} faces, {} pieces; {} error{}, {} warning{}{}", mc.vertices, mc.faces,
                    mc.components.size(), errors, errors == 1 ? "" : "s", warnings, warnings == 1 ? "" : "s",
                    mc.has_errors() ? ": " + mc.problems.front().message : ""));
  }

  // Feature points: those the defined FAPs need must be there.
  int present = 0, estimated = 0;
  std::vector<std::string> missing_needed;
  for (const FeaturePointInfo& fp : feature_points()) {
    present += model.vertex_of(fp.id) >= 0;
    estimated += model.estimated(fp.id);
  }
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n)
    if (model.fap[static_cast<std::size_t>(n)].defined && model.vertex_of(fap_info(n).feature_point) < 0)
      missing_needed.push_back(fmt::format("{} (FAP {})", fap_info(n).feature_point.str(), n));
  add(missing_needed.empty(), "feature points",
      fmt::format("{} of {}{}{}", present, kFeaturePointCount,
                  estimated ? fmt::format(" ({} estimated)", estimated) : std::string(),
                  missing_needed.empty()
                      ? ""
                      : "; missing but needed: " + fmt::format("{}", fmt::join(missing_needed, ", "))));

  // Bodies.
  for (const RigidPart& b : model.rigid_parts) {
    int open = 0;
    const bool closed = closed_body(mesh, b.vertices, &open);
    add(!b.rigid || closed, "body " + b.name,
        fmt::format("{} vertices, {}{}, pivot ({:.4g}, {:.4g}, {:.4g})", b.vertices.size(),
                    b.rigid ? "rigid" : "deforming",
                    closed ? ", closed" : fmt::format(", {} open edges", open), b.pivot.x(), b.pivot.y(),
                    b.pivot.z()));
  }

  // Domains.
  const VertexAdjacency adjacency = vertex_adjacency(mesh);
  auto model_fapu = model.fapu();
  std::vector<char> on_body(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (const RigidPart& b : model.rigid_parts)
    for (int v : b.vertices) on_body[static_cast<std::size_t>(v)] = 1;
  int defined = 0;
  for (int n = kFirstLowLevelFap; n <= kFapCount; ++n) {
    const FapSemantics& s = model.fap[static_cast<std::size_t>(n)];
    if (!s.defined) continue;
    ++defined;
    const int fpv = model.vertex_of(fap_info(n).feature_point);
    const bool holds = fpv >= 0 && std::binary_search(s.domain.begin(), s.domain.end(), fpv);
    const int pieces = pieces_of(adjacency, s.domain, static_cast<std::size_t>(mesh.V.rows()));
    // Head rotation moves every piece of the model; other domains must be one piece.
    const bool whole = fap_rule(n) && fap_rule(n)->kind == DomainKind::everything;
    // Its region: at most max_reach_es ES0 from the feature point (but head rotation's, and a
    // domain all on a body: an eyeball, the tongue).
    std::string reach;
    bool within = true;
    const bool body = std::all_of(s.domain.begin(), s.domain.end(),
                                  [&](int v) { return on_body[static_cast<std::size_t>(v)] != 0; });
    if (model_fapu && holds && !whole && !body && model_fapu->es0 > 0) {
      double far = 0;
      for (int v : s.domain) far = std::max(far, (mesh.V.row(v) - mesh.V.row(fpv)).norm());
      far /= model_fapu->es0;
      within = far <= max_reach_es(n) * (1 + 1e-9);
      reach = within ? fmt::format(", reach {:.3g} ES0", far)
                     : fmt::format(", reach {:.3g} ES0: larger than its region (at most {} ES0)", far,
                                   max_reach_es(n));
    }
    const bool ok = !s.domain.empty() && holds && (whole || pieces == 1) && within;
    add(ok, fmt::format("FAP {} {}", n, fap_info(n).name),
        fmt::format("{} {}, {} vertices, {} piece{}{}{}",
                    s.movement.empty() ? "(default movement)" : s.movement,
                    s.weighting.empty() ? "" : s.weighting, s.domain.size(), pieces, pieces == 1 ? "" : "s",
                    holds ? "" : ", does not hold its feature point", reach));
  }
  add(defined > 0, "FAPs with semantics", fmt::format("{} of {}", defined, kFapCount - 2));

  // FAPU.
  auto fapu = model.fapu();
  if (!fapu) {
    add(false, "FAPU", fapu.error().message);
  } else {
    r.has_fapu = true;
    r.fapu = *fapu;
    add(true, "FAPU",
        fmt::format("IRISD0 {:.4g}, ES0 {:.4g}, ENS0 {:.4g}, MNS0 {:.4g}, MW0 {:.4g} (model units)",
                    fapu->irisd0, fapu->es0, fapu->ens0, fapu->mns0, fapu->mw0));
    const double ratios[] = {fapu->es0 / fapu->mw0, fapu->ens0 / fapu->mns0, fapu->irisd0 / fapu->es0};
    const auto ranges = human_fapu_ranges();
    for (std::size_t k = 0; k < ranges.size(); ++k)
      add(ratios[k] >= ranges[k].lo && ratios[k] <= ranges[k].hi, ranges[k].name,
          fmt::format("{:.3f} (human range {} .. {})", ratios[k], ranges[k].lo, ranges[k].hi));
  }
  return r;
}

std::string to_text(const ModelReport& r) {
  std::string out;
  for (const ModelCheck& c : r.checks)
    out += fmt::format("{:<4}  {:<32} {}\n", c.ok ? "ok" : "FAIL", c.name, c.detail);
  out += r.ok() ? "model check passed\n"
                : fmt::format("model check failed: {} check{}\n", r.failures(), r.failures() == 1 ? "" : "s");
  return out;
}

}  // namespace fae
