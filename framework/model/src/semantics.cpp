// Derivation of semantics from a mesh and its feature points (fae/model/semantics.hpp).
#include <fmt/format.h>
#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "fae/mesh/mesh_components.hpp"
#include "fae/model/semantics.hpp"

namespace fae {
namespace {

Eigen::Vector3d axis(char d) {
  return d == 'x' ? Eigen::Vector3d::UnitX() : d == 'y' ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

// Centre of the sphere that best fits the points (algebraic least squares); the centroid when
// the points are not spread enough to fit one.
Eigen::Vector3d sphere_centre(const Mesh& mesh, const std::vector<int>& vertices, double* residual) {
  Eigen::MatrixXd A(static_cast<Eigen::Index>(vertices.size()), 4);
  Eigen::VectorXd b(static_cast<Eigen::Index>(vertices.size()));
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.V.row(vertices[i]).transpose();
    A.row(static_cast<Eigen::Index>(i)) << 2 * p.x(), 2 * p.y(), 2 * p.z(), 1;
    b(static_cast<Eigen::Index>(i)) = p.squaredNorm();
    centroid += p;
  }
  centroid /= double(std::max<std::size_t>(1, vertices.size()));
  *residual = 1e30;
  if (vertices.size() < 8) return centroid;
  const Eigen::Vector4d x = A.colPivHouseholderQr().solve(b);
  const Eigen::Vector3d c = x.head<3>();
  const double r2 = x(3) + c.squaredNorm();
  if (!(r2 > 0) || !c.allFinite()) return centroid;
  const double r = std::sqrt(r2);
  double worst = 0;
  for (int v : vertices) worst = std::max(worst, std::abs((mesh.V.row(v).transpose() - c).norm() - r));
  *residual = worst / r;
  return c;
}

// The reach of a piece rule's disc on the skin (an ear), in ES0.
constexpr double kSkinPartReachEs = 0.9;

}  // namespace

double max_reach_es(int fap) {
  if (fap == 3 || fap == 14 || fap == 15) return 2.5;
  if (fap >= 65 && fap <= 68) return 1.3;
  return 1.0;
}

bool fap_needs_body(int fap) { return (fap >= 23 && fap <= 30) || (fap >= 43 && fap <= 47); }

Expected<double> rule_reach(const FaceModel& model, const FapRule& rule) {
  auto fapu = model.fapu();
  const double cap = fapu ? max_reach_es(rule.fap) * fapu->es0 : std::numeric_limits<double>::infinity();
  if (rule.unit != FapuKind::none) {
    if (!fapu) return fapu.error();
    return std::min(cap, rule.factor * fapu->unit(rule.unit) * 1024.0);
  }
  auto a = model.feature_point(rule.reach_from), b = model.feature_point(rule.reach_to);
  if (!a || !b)
    return make_error(ErrorCode::invalid_model,
                      fmt::format("FAP {}: its reach needs feature points {} and {}", rule.fap,
                                  rule.reach_from.str(), rule.reach_to.str()));
  return std::min(cap, rule.factor * (*a - *b).norm());
}

bool inside_planes(const FaceModel& model, const FapRule& rule, const Eigen::Vector3d& p) {
  for (const PlaneRule& plane : rule.planes) {
    if (!plane.valid()) continue;
    auto a = model.feature_point(plane.a), b = model.feature_point(plane.b),
         k = model.feature_point(plane.keep);
    if (!a || !b || !k) continue;
    const Eigen::Vector3d n = (*b - *a).cross(axis(plane.direction));
    const double side = (*k - *a).dot(n);
    if ((p - *a).dot(n) * side < 0) return false;
  }
  return true;
}

Expected<std::vector<int>> disc_domain(const FaceModel& model, const FapRule& rule,
                                       const VertexAdjacency& adjacency, const std::vector<char>& allowed) {
  const int centre = model.vertex_of(fap_info(rule.fap).feature_point);
  if (centre < 0)
    return make_error(ErrorCode::invalid_model, fmt::format("FAP {}: feature point {} is missing", rule.fap,
                                                            fap_info(rule.fap).feature_point.str()));
  auto reach = rule_reach(model, rule);
  if (!reach) return reach.error();
  const Mesh& mesh = model.mesh;
  const Eigen::Vector3d p0 = mesh.V.row(centre).transpose();
  auto inside = [&](int v) {
    const Eigen::Vector3d p = mesh.V.row(v).transpose();
    return allowed[static_cast<std::size_t>(v)] && (p - p0).norm() <= *reach && inside_planes(model, rule, p);
  };
  std::vector<char> seen(static_cast<std::size_t>(mesh.V.rows()), 0);
  std::vector<int> domain{centre}, stack{centre};
  seen[static_cast<std::size_t>(centre)] = 1;
  while (!stack.empty()) {
    const int v = stack.back();
    stack.pop_back();
    for (int w : adjacency.of(v))
      if (!seen[static_cast<std::size_t>(w)] && inside(w)) {
        seen[static_cast<std::size_t>(w)] = 1;
        domain.push_back(w);
        stack.push_back(w);
      }
  }
  std::sort(domain.begin(), domain.end());
  return domain;
}

Expected<DeriveReport> derive_semantics(FaceModel& model) {
  DeriveReport report;
  const Mesh& mesh = model.mesh;
  const MeshComponents components = connected_components(mesh);
  const int piece_count = components.count;
  const std::vector<int>& piece = components.vertex_component;
  auto piece_vertices = [&](int label) {
    std::vector<int> out;
    for (std::size_t v = 0; v < piece.size(); ++v)
      if (piece[v] == label) out.push_back(static_cast<int>(v));
    return out;
  };
  // The largest piece is taken to be the skin: a feature point on it has no rigid part.
  const auto& sizes = components.vertex_counts;
  const int skin_piece = piece_count ? int(std::max_element(sizes.begin(), sizes.end()) - sizes.begin()) : -1;

  // Bodies: rigid parts, and the tongue.
  struct RigidRule {
    const char* name;
    FeaturePointId at;
    bool sphere, rigid;
  };
  for (const RigidRule& r :
       {RigidRule{"eye_l", {3, 5}, true, true}, RigidRule{"eye_r", {3, 6}, true, true},
        RigidRule{"teeth_upper", {9, 10}, false, true}, RigidRule{"teeth_lower", {9, 11}, false, true},
        RigidRule{"tongue", {6, 1}, false, false}, RigidRule{"spine", {7, 1}, false, true}}) {
    if (model.rigid_part(r.name)) {
      report.kept.push_back(fmt::format("rigid part {}", r.name));
      continue;
    }
    const int v = model.vertex_of(r.at);
    if (v < 0 || piece[static_cast<std::size_t>(v)] < 0) continue;
    if (piece[static_cast<std::size_t>(v)] == skin_piece) {
      report.derived.push_back(
          fmt::format("no rigid part {}: feature point {} is on the skin", r.name, r.at.str()));
      continue;
    }
    RigidPart part;
    part.name = r.name;
    part.rigid = r.rigid;
    part.vertices = piece_vertices(piece[static_cast<std::size_t>(v)]);
    double residual = 1e30;
    const Eigen::Vector3d centre = sphere_centre(mesh, part.vertices, &residual);
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int q : part.vertices) centroid += mesh.V.row(q).transpose();
    centroid /= double(part.vertices.size());
    part.pivot = (r.sphere && residual < 0.05) ? centre : centroid;
    report.derived.push_back(
        fmt::format("rigid part {}: {} vertices at {}, pivot ({:.3g}, {:.3g}, {:.3g}) ({})", r.name,
                    part.vertices.size(), r.at.str(), part.pivot.x(), part.pivot.y(), part.pivot.z(),
                    (r.sphere && residual < 0.05) ? "sphere centre" : "centroid"));
    model.rigid_parts.push_back(std::move(part));
  }

  // FAP domains.
  const VertexAdjacency adjacency = vertex_adjacency(mesh);
  for (const FapRule& rule : fap_rules()) {
    FapSemantics& s = model.fap[static_cast<std::size_t>(rule.fap)];
    if (s.defined) {
      report.kept.push_back(fmt::format("FAP {}", rule.fap));
      continue;
    }
    const FapInfo& info = fap_info(rule.fap);
    const FeaturePointId fp = info.feature_point;
    const int centre = model.vertex_of(fp);
    if (fap_needs_body(rule.fap) && (centre < 0 || piece[static_cast<std::size_t>(centre)] == skin_piece)) {
      const char* part = fp.group == 6 ? "tongue" : "eyeball";
      report.not_applicable.push_back(rule.fap);
      report.not_applicable_why.push_back(
          centre < 0
              ? fmt::format("FAP {} {}: not applicable, the head has no {} (feature point {} absent)",
                            rule.fap, info.name, part, fp.str())
              : fmt::format("FAP {} {}: not applicable, the head has no {} (feature point {} is on the "
                            "skin)",
                            rule.fap, info.name, part, fp.str()));
      continue;
    }
    if (centre < 0) {
      report.derived.push_back(
          fmt::format("FAP {} {}: not derived, feature point {} is missing", rule.fap, info.name, fp.str()));
      continue;
    }
    std::vector<int> domain;
    if (rule.kind == DomainKind::everything) {
      for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
        if (piece[static_cast<std::size_t>(v)] >= 0) domain.push_back(int(v));
    } else if (rule.kind == DomainKind::piece && piece[static_cast<std::size_t>(centre)] != skin_piece) {
      domain = piece_vertices(piece[static_cast<std::size_t>(centre)]);
    } else {
      // A disc; a part of the skin where the rule would take its piece (an ear that is not a mesh
      // of its own): a disc of the ear's size, on its side of the midline.
      FapRule disc = rule;
      if (rule.kind == DomainKind::piece) {
        disc.kind = DomainKind::disc;
        disc.unit = FapuKind::es;
        disc.factor = kSkinPartReachEs;
        disc.planes = {
            PlaneRule{{9, 3}, {11, 1}, 'z', fp.index % 2 ? FeaturePointId{3, 7} : FeaturePointId{3, 12}},
            PlaneRule{}};
      }
      std::vector<char> same_piece(piece.size());
      for (std::size_t v = 0; v < piece.size(); ++v)
        same_piece[v] = piece[v] == piece[static_cast<std::size_t>(centre)];
      auto d = disc_domain(model, disc, adjacency, same_piece);
      if (!d) {
        report.derived.push_back(
            fmt::format("FAP {} {}: not derived: {}", rule.fap, info.name, d.error().message));
        continue;
      }
      domain = std::move(*d);
    }
    s.defined = true;
    s.movement = rule.movement;
    s.domain = std::move(domain);
    s.bounds.clear();
    for (FeaturePointId b : rule.bounds)
      if (b.valid() && model.vertex_of(b) >= 0) s.bounds.push_back(model.vertex_of(b));
    std::sort(s.bounds.begin(), s.bounds.end());
    s.bounds.erase(std::unique(s.bounds.begin(), s.bounds.end()), s.bounds.end());
    s.carries.clear();
    for (const char* c : rule.carries)
      if (c && model.rigid_part(c)) s.carries.emplace_back(c);
    report.derived.push_back(fmt::format("FAP {} {}: {} ({} vertices, {} bounds)", rule.fap, info.name,
                                         rule.movement, s.domain.size(), s.bounds.size()));
  }
  return report;
}

}  // namespace fae
