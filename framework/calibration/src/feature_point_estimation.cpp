// Setting aside and estimating feature points (fae/calibration/feature_point_estimation.hpp).
#include "fae/calibration/feature_point_estimation.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "fae/mesh/mesh_components.hpp"
#include "fae/mesh/mesh_edges.hpp"

namespace fae {
namespace {

using Matrix = Eigen::MatrixXd;

bool is_eye_point(FeaturePointId id) { return id.group == 3 && id.index != 5 && id.index != 6; }

// The contours a point may be refined onto: 0 the eye's margin (the inner lids and the corners),
// 1 the inner lip contour; -1 none. Each is measured by the distance between its ends.
int contour_of(FeaturePointId id) {
  if (id.group == 3 && (id.index <= 4 || id.index == 7 || id.index == 8 || id.index == 11 || id.index == 12))
    return 0;
  if (id.group == 2 && id.index >= 2 && id.index <= 9) return 1;
  return -1;
}
constexpr FeaturePointId kContourEnds[2][2] = {{{3, 7}, {3, 11}}, {{2, 4}, {2, 5}}};
constexpr double kContourReach = 0.25;  // of the contour's width

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
  return v[v.size() / 2];
}

}  // namespace

std::vector<FeaturePointId> estimation_needs(const FaceModel& target) {
  std::vector<FeaturePointId> missing;
  for (FeaturePointId id :
       {FeaturePointId{2, 1}, FeaturePointId{8, 3}, FeaturePointId{8, 4}, FeaturePointId{9, 3}})
    if (target.vertex_of(id) < 0) missing.push_back(id);
  int eye = 0;
  for (const FeaturePointInfo& fp : feature_points())
    eye += is_eye_point(fp.id) && target.vertex_of(fp.id) >= 0;
  if (eye < 2) missing.push_back({3, 7});  // stands for "two eye points"
  return missing;
}

Expected<FeaturePointEstimation> estimate_feature_points(FaceModel& target, const FaceModel& reference,
                                                         const EstimationOptions& options,
                                                         const std::string& source) {
  FeaturePointEstimation out;
  const double reference_height = head_height(reference.mesh);
  if (!(reference_height > 0))
    return make_error(ErrorCode::invalid_model,
                      "estimating feature points: the reference head has no height");

  // The body (index into rigid_parts) of each reference vertex; -1: the skin.
  std::vector<int> reference_body(static_cast<std::size_t>(reference.mesh.V.rows()), -1);
  for (std::size_t i = 0; i < reference.rigid_parts.size(); ++i)
    for (int v : reference.rigid_parts[i].vertices)
      reference_body[static_cast<std::size_t>(v)] = static_cast<int>(i);

  // The given points the reference also has.
  std::vector<FeaturePointId> given;
  for (const FeaturePointInfo& fp : feature_points())
    if (target.vertex_of(fp.id) >= 0 && reference.vertex_of(fp.id) >= 0) given.push_back(fp.id);
  auto rows = [&](const std::vector<FeaturePointId>& ids, const FaceModel& m, std::size_t skip) {
    Matrix x(static_cast<Eigen::Index>(ids.size() - (skip < ids.size())), 3);
    for (std::size_t i = 0, k = 0; i < ids.size(); ++i)
      if (i != skip) x.row(Eigen::Index(k++)) = m.feature_point(ids[i])->transpose();
    return x;
  };

  // Far points, worst first, one at a time: each judged by the similarity of the others.
  std::vector<double> residuals;
  while (given.size() >= 6) {
    residuals.assign(given.size(), 0);
    std::size_t worst = 0;
    double worst_ratio = 0, worst_limit = 0;
    for (std::size_t i = 0; i < given.size(); ++i) {
      const Similarity s = fit_similarity(rows(given, reference, i), rows(given, target, i));
      const Eigen::Vector3d at = s(*reference.feature_point(given[i]));
      residuals[i] = (at - *target.feature_point(given[i])).norm();
      const double limit = options.outlier_head_heights * reference_height * s.scale;
      if (residuals[i] / limit > worst_ratio)
        worst = i, worst_ratio = residuals[i] / limit, worst_limit = limit;
    }
    if (worst_ratio <= 1) break;
    const FeaturePointId id = given[worst];
    const int v = target.vertex_of(id);
    const std::string reason =
        fmt::format("{:.4g} from where the other points put it (more than {:.4g}, {} head heights)",
                    residuals[worst], worst_limit, options.outlier_head_heights);
    if (!options.set_aside_outliers)
      return make_error(ErrorCode::out_of_range,
                        fmt::format("{}: feature point {} at vertex {} is {}", source, id.str(), v, reason));
    out.set_aside.push_back({id, v, 0, reason});
    target.feature_vertex[static_cast<std::size_t>(feature_point_slot(id))] = -1;
    given.erase(given.begin() + std::ptrdiff_t(worst));
  }
  out.kept = static_cast<int>(given.size());
  out.typical_residual = median(residuals);
  if (!options.estimate) return out;

  bool complete = true;
  for (const FeaturePointInfo& fp : feature_points())
    complete &= target.vertex_of(fp.id) >= 0 || reference.vertex_of(fp.id) < 0;
  if (complete) return out;
  if (const auto needs = estimation_needs(target); !needs.empty()) {
    std::vector<std::string> names;
    for (FeaturePointId id : needs) names.push_back(id == FeaturePointId{3, 7} ? "two eye points" : id.str());
    return make_error(
        ErrorCode::invalid_model,
        fmt::format("{}: cannot estimate the missing feature points without {} (needed at the "
                    "least: the chin 2.1, the mouth corners 8.3 and 8.4, the nose tip 9.3 and two "
                    "eye points of 3.1 .. 3.14)",
                    source, fmt::join(names, ", ")));
  }

  // The reference calibrated onto the points kept.
  Fdp fdp;
  fdp.source = source;
  for (FeaturePointId id : given) fdp.points.push_back({id, *target.feature_point(id), 0});
  CalibrationOptions co = options.calibration;
  co.texture = false;
  auto calibrated = calibrate(reference, fdp, co);
  if (!calibrated) return calibrated.error().with_context("estimating the missing feature points");
  const FaceModel& warped = calibrated->model;
  out.placed = fit_similarity(rows(given, reference, given.size()), rows(given, target, given.size()));

  // Where each kind of point may go: skin points on the pieces holding given skin points, body
  // points on the other pieces; contour points onto the mesh's borders (its openings: eyes
  // without eyeballs, a mouth cut open).
  const MeshComponents pieces = connected_components(target.mesh);
  const auto& piece = pieces.vertex_component;
  std::vector<char> skin_piece(static_cast<std::size_t>(std::max(pieces.count, 0)), 0);
  for (FeaturePointId id : given)
    if (reference_body[static_cast<std::size_t>(reference.vertex_of(id))] < 0) {
      const int p = piece[static_cast<std::size_t>(target.vertex_of(id))];
      if (p >= 0) skin_piece[static_cast<std::size_t>(p)] = 1;
    }
  const auto nv = static_cast<std::size_t>(target.mesh.V.rows());
  auto on_skin = [&](std::size_t v) {
    return piece[v] >= 0 && skin_piece[static_cast<std::size_t>(piece[v])];
  };
  std::vector<char> taken(nv, 0), border(nv, 0);
  for (const auto& e : boundary_edges(target.mesh, mesh_edges(target.mesh)))
    border[std::size_t(e[0])] = border[std::size_t(e[1])] = 1;
  for (const FeaturePointInfo& fp : feature_points())
    if (const int v = target.vertex_of(fp.id); v >= 0) taken[static_cast<std::size_t>(v)] = 1;
  // The free vertex nearest `at` of those `allowed` takes, and its squared distance (-1: none).
  auto nearest = [&](const Eigen::Vector3d& at, auto allowed) {
    std::pair<int, double> best{-1, std::numeric_limits<double>::infinity()};
    for (std::size_t v = 0; v < nv; ++v) {
      if (taken[v] || piece[v] < 0 || !allowed(v)) continue;
      const double d2 = (target.mesh.V.row(Eigen::Index(v)).transpose() - at).squaredNorm();
      if (d2 < best.second) best = {static_cast<int>(v), d2};
    }
    return best;
  };
  // Each reference body's size about its own centroid, as warped (a body's pivot may lie far
  // off it: the lower teeth turn about the jaw's joint).
  std::vector<double> body_size;
  for (RigidPart b : warped.rigid_parts) {
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int v : b.vertices) centroid += warped.mesh.V.row(v).transpose();
    b.pivot = centroid / double(std::max<std::size_t>(1, b.vertices.size()));
    body_size.push_back(std::max(body_radius(warped.mesh, b), 1e-12));
  }

  for (const FeaturePointInfo& fp : feature_points()) {
    if (target.vertex_of(fp.id) >= 0) continue;
    const int rv = reference.vertex_of(fp.id);
    if (rv < 0) continue;
    const Eigen::Vector3d at = warped.mesh.V.row(rv).transpose();
    const int body = reference_body[static_cast<std::size_t>(rv)];
    // A body's point must lie on a body of the target near where the reference's is: within the
    // reference body's size of the point.
    auto [best, best_d2] =
        body < 0 ? nearest(at, on_skin) : nearest(at, [&](std::size_t v) { return !on_skin(v); });
    if (body >= 0 && (best < 0 || std::sqrt(best_d2) > body_size[static_cast<std::size_t>(body)])) {
      const std::string& name = reference.rigid_parts[static_cast<std::size_t>(body)].name;
      if (name != "spine") {
        out.not_estimated.push_back(
            fmt::format("{}: the head has no {} where the other points put it", fp.id.str(), name));
        continue;
      }
      // The spine is inside the neck: without a body of its own, on the skin nearest it.
      std::tie(best, best_d2) = nearest(at, on_skin);
    }
    if (best < 0) continue;
    // Refined by the target's own geometry: a point of the eye's margin or the inner lip contour
    // goes onto the border of the opening there, when the head has one (an eye without its
    // eyeball, a mouth cut open) near enough: within a quarter of the eye's width or of the
    // mouth's, as the warped reference has them.
    std::string on;
    if (const int contour = contour_of(fp.id); contour >= 0) {
      const FeaturePointId(&ends)[2] = kContourEnds[contour];
      const double width = (*warped.feature_point(ends[0]) - *warped.feature_point(ends[1])).norm();
      const auto [near, near_d2] = nearest(at, [&](std::size_t v) { return border[v] && on_skin(v); });
      if (near >= 0 && near_d2 <= std::pow(kContourReach * width, 2)) {
        best = near;
        best_d2 = near_d2;
        on = contour == 0 ? "the eye opening's border" : "the mouth opening's border";
      }
    }
    taken[static_cast<std::size_t>(best)] = 1;
    const auto slot = static_cast<std::size_t>(feature_point_slot(fp.id));
    target.feature_vertex[slot] = best;
    FeaturePointEstimate e;
    e.id = fp.id;
    e.vertex = best;
    e.refined_on = on;
    e.snap = std::sqrt(best_d2);
    e.uncertainty = e.snap + out.typical_residual;
    target.feature_uncertainty[slot] = e.uncertainty;
    out.estimated.push_back(e);
  }
  return out;
}

}  // namespace fae
