#include "fae/calibration/calibration.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "calibration_field.hpp"
#include "fae/calibration/rbf_interpolation.hpp"
#include "fae/calibration/texture_calibration.hpp"
#include "untangle.hpp"

namespace fae {
namespace {

using Matrix = Eigen::MatrixXd;

std::string where(const Fdp& fdp, const FdpPoint& p) {
  return p.line > 0 ? fmt::format("{}:{}", fdp.source, p.line) : fdp.source;
}

std::string vec(const Eigen::Vector3d& v) {
  return fmt::format("({:.6g}, {:.6g}, {:.6g})", v.x(), v.y(), v.z());
}

// Affine rank test: the smallest singular value of the centred points against the largest.
bool on_one_plane(const Matrix& points) {
  if (points.rows() < 4) return true;
  const Matrix c = points.rowwise() - points.colwise().mean();
  const Eigen::JacobiSVD<Matrix> svd(c);
  const auto& s = svd.singularValues();
  return s[0] <= 0 || s[2] <= 1e-6 * s[0];
}

// How far a body's own scale (from the points it holds) may depart from the similarity's: the
// quad head's teeth, 1.09 and 1.15 times the built-in head's in height, scaled so, came through
// the cheeks at the mouth corners; they are translated only, and their points reported.
constexpr double kBodyScaleRange = 1.08;
// And how far it may turn beyond it, in degrees.
constexpr double kBodyTurnDegrees = 20;

std::string kernel_list(const CalibrationOptions& o) {
  if (o.kernel_ids.empty())
    return fmt::format("{} kernel{}", o.kernels.size(), o.kernels.size() == 1 ? "" : "s");
  return o.multilevel ? fmt::format("{}", fmt::join(o.kernel_ids, ", ")) : o.kernel_ids.front();
}

}  // namespace

double Similarity::degrees() const { return Eigen::AngleAxisd(rotation).angle() * 180.0 / std::numbers::pi; }

Similarity fit_similarity(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to) {
  Similarity out;
  // Points on one line leave the rotation about it free: a translation then.
  auto spread = [](const Matrix& p) {
    const Matrix c = p.rowwise() - p.colwise().mean();
    const Eigen::JacobiSVD<Matrix> svd(c);
    const auto& s = svd.singularValues();
    return s.size() >= 2 && s[0] > 0 && s[1] > 1e-9 * s[0];
  };
  if (from.rows() >= 3 && from.rows() == to.rows() && spread(from) && spread(to)) {
    const Eigen::Matrix4d u = Eigen::umeyama(from.transpose(), to.transpose(), true);
    const double det = u.topLeftCorner<3, 3>().determinant();
    if (u.allFinite() && det > 0) {
      out.scale = std::cbrt(det);
      out.rotation = u.topLeftCorner<3, 3>() / out.scale;
      out.translation = u.topRightCorner<3, 1>();
      return out;
    }
  }
  if (from.rows() > 0 && from.rows() == to.rows())
    out.translation = (to.colwise().mean() - from.colwise().mean()).transpose();
  return out;
}

double head_height(const Mesh& mesh) {
  if (mesh.V.rows() == 0) return 0;
  return mesh.V.col(1).maxCoeff() - mesh.V.col(1).minCoeff();
}

Expected<void> validate_fdp(const Fdp& fdp, const FaceModel& model) {
  const std::string src = fdp.source.empty() ? std::string("FDP") : fdp.source;
  if (fdp.points.empty()) return make_error(ErrorCode::parse, src + ": no feature points to calibrate to");
  const double height = head_height(model.mesh);
  if (!(height > 0) || !std::isfinite(height))
    return make_error(ErrorCode::invalid_model,
                      fmt::format("model {}: no vertical extent to measure", model.name));
  const auto n = static_cast<Eigen::Index>(fdp.points.size());
  Matrix x(n, 3), y(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const FdpPoint& p = fdp.points[static_cast<std::size_t>(i)];
    auto at = model.feature_point(p.id);
    if (!at)
      return make_error(ErrorCode::not_found,
                        fmt::format("{}: feature point {}: the model {} has no vertex for it", where(fdp, p),
                                    p.id.str(), model.name));
    if (!p.position.allFinite())
      return make_error(ErrorCode::out_of_range, fmt::format("{}: feature point {}: position is not finite",
                                                             where(fdp, p), p.id.str()));
    x.row(i) = at->transpose();
    y.row(i) = p.position.transpose();
  }
  const double scale = fit_similarity(x, y).scale;
  const double coincide = 1e-6 * height * scale;
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = i + 1; j < n; ++j) {
      const FdpPoint& a = fdp.points[static_cast<std::size_t>(i)];
      const FdpPoint& b = fdp.points[static_cast<std::size_t>(j)];
      if (model.vertex_of(a.id) == model.vertex_of(b.id))
        return make_error(
            ErrorCode::invalid_model,
            fmt::format("{}: feature points {} and {} are one vertex ({}) of the model {}: they "
                        "cannot move to two places",
                        where(fdp, b), a.id.str(), b.id.str(), model.vertex_of(a.id), model.name));
      const double d = (y.row(i) - y.row(j)).norm();
      if (d <= coincide)
        return make_error(
            ErrorCode::out_of_range,
            fmt::format("{}: feature points {} and {} (line {}) coincide: {} and {} are {:.3g} apart, "
                        "expected distinct points (more than 1e-6 of the head's height, {:.3g})",
                        where(fdp, b), b.id.str(), a.id.str(), a.line, vec(y.row(j)), vec(y.row(i)), d,
                        coincide));
    }
  if (n >= 4 && on_one_plane(y) && !on_one_plane(x))
    return make_error(
        ErrorCode::out_of_range,
        fmt::format("{}: all {} feature points lie on one plane while the model's do not: the "
                    "calibration would flatten the face (expected 3D positions, not a picture's)",
                    src, n));
  // Far outside: a point more than half a head from where a similarity fit of the others puts it
  // (leave one out, so the point cannot pull the fit toward itself). Fewer than 6 points do not
  // place a head well enough to judge one of them.
  if (n >= 6) {
    Eigen::Index worst = -1;
    double worst_ratio = 1, worst_r = 0, worst_limit = 0;
    Matrix xo(n - 1, 3), yo(n - 1, 3);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0, k = 0; j < n; ++j)
        if (j != i) xo.row(k) = x.row(j), yo.row(k++) = y.row(j);
      const Similarity ti = fit_similarity(xo, yo);
      const double r = (ti(x.row(i).transpose()) - y.row(i).transpose()).norm();
      const double limit = 0.5 * height * ti.scale;
      if (r > worst_ratio * limit) worst = i, worst_ratio = r / limit, worst_r = r, worst_limit = limit;
    }
    if (worst >= 0) {
      const FdpPoint& p = fdp.points[static_cast<std::size_t>(worst)];
      return make_error(
          ErrorCode::out_of_range,
          fmt::format("{}: feature point {} at {} is far outside the head: {:.4g} from where the "
                      "other points put it, expected within half the head's height ({:.4g})",
                      where(fdp, p), p.id.str(), vec(p.position), worst_r, worst_limit));
    }
  }
  return {};
}

Expected<void> use_kernels(CalibrationOptions& options, const Registry& registry,
                           std::span<const std::string> ids) {
  std::vector<std::shared_ptr<const RbfKernel>> out;
  for (const std::string& id : ids) {
    auto k = registry.create<RbfKernel>(id);
    if (!k) return k.error().with_context("calibration kernel");
    out.emplace_back(std::move(*k));
  }
  options.kernels = std::move(out);
  options.kernel_ids.assign(ids.begin(), ids.end());
  return {};
}

Untangled untangle(const FaceModel& model, const Fdp& fdp, Mesh& reshaped) {
  const Mesh& mesh = model.mesh;
  const auto nv = static_cast<std::size_t>(mesh.V.rows());
  // Held: the transmitted feature points (exact) and the bodies (one translation each).
  std::vector<char> held(nv, 0), moved(nv, 0);
  for (const FdpPoint& p : fdp.points)
    if (const int v = model.vertex_of(p.id); v >= 0) held[static_cast<std::size_t>(v)] = 1;
  for (const RigidPart& part : model.rigid_parts)
    for (int v : part.vertices) held[static_cast<std::size_t>(v)] = 1;
  Untangled out;
  out.turned = calibration::untangle_faces(mesh, reshaped.V, held, {}, moved);
  out.moved = static_cast<int>(std::count(moved.begin(), moved.end(), 1));
  return out;
}

int clear_eyeballs(const FaceModel& model, const Fdp& fdp, FaceModel& reshaped) {
  constexpr double kShell = 0.1;  // the clearance kept, at most, in radii
  const Mesh& mesh = model.mesh;
  const auto nv = static_cast<std::size_t>(mesh.V.rows());
  std::vector<char> free(nv, 1), moved(nv, 0);
  for (const RigidPart& part : model.rigid_parts)
    for (int v : part.vertices) free[static_cast<std::size_t>(v)] = 0;
  for (const FdpPoint& p : fdp.points)
    if (const int v = model.vertex_of(p.id); v >= 0) free[static_cast<std::size_t>(v)] = 0;
  const int left = model.vertex_of({3, 5}), right = model.vertex_of({3, 6});
  for (std::size_t i = 0; i < model.rigid_parts.size(); ++i) {
    const RigidPart& ball = model.rigid_parts[i];
    const bool holds_pupil = std::any_of(ball.vertices.begin(), ball.vertices.end(),
                                         [&](int v) { return v == left || v == right; });
    if (!ball.rigid || !holds_pupil) continue;
    // Its radius before and after (a ball scaled with the head: the clearance scales with it).
    const double r0 = body_radius(mesh, ball);
    const double r = body_radius(reshaped.mesh, reshaped.rigid_parts[i]);
    if (!(r0 > 0) || !(r > 0)) continue;
    const double k = r / r0;
    const Eigen::Vector3d centre = reshaped.rigid_parts[i].pivot;
    for (std::size_t v = 0; v < nv; ++v) {
      if (!free[v]) continue;
      const double clearance = (mesh.V.row(Eigen::Index(v)).transpose() - ball.pivot).norm() - r0;
      if (!(clearance >= 0)) continue;  // inside before
      const Eigen::Vector3d out = reshaped.mesh.V.row(Eigen::Index(v)).transpose() - centre;
      const double need = r + std::min(k * clearance, kShell * r), now = out.norm();
      if (!(now < need)) continue;
      // Out along the direction it had from the centre before the warp: the lid lies over the
      // ball as it did (along the warped direction, pushed lids came out steep at the eye's
      // corners, and the eyeball thrust folded them sooner).
      const Eigen::Vector3d before = mesh.V.row(Eigen::Index(v)).transpose() - ball.pivot;
      reshaped.mesh.V.row(Eigen::Index(v)) = (centre + before * (need / (r0 + clearance))).transpose();
      moved[v] = 1;
    }
  }
  return static_cast<int>(std::count(moved.begin(), moved.end(), 1));
}

FaceModel transformed(const FaceModel& model, const Similarity& map) {
  FaceModel out = model;
  const Eigen::Matrix3d a = map.scale * map.rotation;
  out.mesh.V = (model.mesh.V * a.transpose()).rowwise() + map.translation.transpose();
  if (model.mesh.N.rows() == model.mesh.V.rows()) out.mesh.N = model.mesh.N * map.rotation.transpose();
  for (RigidPart& part : out.rigid_parts) part.pivot = map(part.pivot);
  for (FapSemantics& s : out.fap) {
    auto px = s.params.find("pivot_x"), py = s.params.find("pivot_y"), pz = s.params.find("pivot_z");
    if (px != s.params.end() && py != s.params.end() && pz != s.params.end()) {
      const Eigen::Vector3d p = map({px->second, py->second, pz->second});
      px->second = p.x();
      py->second = p.y();
      pz->second = p.z();
    }
    for (const char* length : {"radius", "pupil_radius"})
      if (auto it = s.params.find(length); it != s.params.end()) it->second *= map.scale;
  }
  return out;
}

Expected<Calibration> calibrate(const FaceModel& given, const Fdp& fdp, const CalibrationOptions& options) {
  if (options.kernels.empty() || !options.kernels.front())
    return make_error(ErrorCode::invalid_argument, "calibrate: no RBF kernel given");
  if (auto v = validate_fdp(fdp, given); !v) return v.error();
  const std::string src = fdp.source.empty() ? std::string("FDP") : fdp.source;
  Calibration out;
  CalibrationReport& report = out.report;
  const auto n = static_cast<Eigen::Index>(fdp.points.size());
  report.points = static_cast<int>(n);
  Matrix x(n, 3), y(n, 3), d(n, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    const FdpPoint& p = fdp.points[static_cast<std::size_t>(i)];
    x.row(i) = given.feature_point(p.id)->transpose();
    y.row(i) = p.position.transpose();
  }
  // The similarity first, on the whole model: the field then only reshapes.
  report.similarity = fit_similarity(x, y);
  const FaceModel model = transformed(given, report.similarity);
  const double height = head_height(model.mesh);
  report.head_height = height;
  for (Eigen::Index i = 0; i < n; ++i) {
    x.row(i) = model.feature_point(fdp.points[static_cast<std::size_t>(i)].id)->transpose();
    d.row(i) = y.row(i) - x.row(i);
  }

  // Scale-free kernels (r, r^2 log r, r^3): every level spans the same space as one level through
  // all the points, where the interpolant is unique, so the levels would only add rounding.
  bool multilevel = options.multilevel;
  std::vector<std::string> early_notes;
  if (multilevel && std::all_of(options.kernels.begin(), options.kernels.end(), [](const auto& k) {
        return k && std::string_view(k->family()) == "polyharmonic";
      })) {
    multilevel = false;
    early_notes.push_back(
        "polyharmonic kernel: one level through every point (finer levels span the same space, where the "
        "interpolant is unique)");
  }
  MultilevelRbfOptions mo;
  mo.kernels = multilevel ? options.kernels : std::vector{options.kernels.front()};
  mo.max_levels = multilevel ? options.max_levels : 1;
  mo.coarsest_size = std::max(1, options.coarsest_size);
  mo.support_factor = options.support_factor;
  mo.global_scale = options.global_scale;
  mo.polynomial.polynomial_degree = 1;
  mo.polynomial.allow_lower_degree = true;
  const std::string context =
      fmt::format("calibrating {} to {} ({} points, {} {})", model.name, src, n,
                  options.multilevel ? "multilevel" : "single level", kernel_list(options));
  auto field = calibration::fit_field(x, d, mo);
  if (!field) return field.error().with_context(context);
  report.levels = field->levels();
  report.notes = early_notes;
  if (report.similarity.degrees() > 1)
    report.notes.push_back(fmt::format(
        "the FDP is turned by {:.3g} degrees from the model: the calibrated model is in the FDP's frame, "
        "whose axes the FAPs then move along (y up, z toward the viewer)",
        report.similarity.degrees()));
  report.notes.insert(report.notes.end(), field->notes.begin(), field->notes.end());

  // Every vertex, then the pivots.
  const Matrix vertices = model.mesh.V;
  auto moved = field->evaluate(vertices);
  if (!moved) return moved.error().with_context(context);
  out.model = model;
  FaceModel& m = out.model;
  m.mesh.V += *moved;
  m.mesh.N.resize(0, 3);  // stale; the renderer and the sinks compute normals
  if (!fdp.name.empty()) m.name = given.name + "-" + fdp.name;

  auto displacement_at = [&](const Eigen::Vector3d& p) -> Expected<Eigen::Vector3d> {
    Matrix q(1, 3);
    q.row(0) = p.transpose();
    auto r = field->evaluate(q);
    if (!r) return r.error();
    return Eigen::Vector3d(r->row(0).transpose());
  };

  // Every body apart from the skin (the rigid parts, the tongue included: it bends only under its
  // own FAPs) moves by one translation.
  std::vector<std::string> rigid_inexact;  // feature points on parts that cannot meet them all
  for (RigidPart& part : m.rigid_parts) {
    std::vector<char> in(static_cast<std::size_t>(m.mesh.V.rows()), 0);
    for (int v : part.vertices) in[static_cast<std::size_t>(v)] = 1;
    // The transmitted feature points the part holds.
    std::vector<std::string> anchors;
    std::vector<Eigen::Vector3d> from, to;
    for (Eigen::Index i = 0; i < n; ++i) {
      const int v = model.vertex_of(fdp.points[static_cast<std::size_t>(i)].id);
      if (v >= 0 && in[static_cast<std::size_t>(v)]) {
        anchors.push_back(fdp.points[static_cast<std::size_t>(i)].id.str());
        from.emplace_back(x.row(i).transpose());
        to.emplace_back(fdp.points[static_cast<std::size_t>(i)].position);
      }
    }
    // One translation: the displacement of the point it holds, or the field's at its pivot. A
    // part holding several also takes their own similarity about their centroid (the teeth of a
    // face whose teeth are not in the proportion of the whole), within kBodyScaleRange and
    // kBodyTurnDegrees of the global one; their displacements may still differ beyond that (a
    // tongue of another shape): they cannot all be met.
    Eigen::Vector3d t = Eigen::Vector3d::Zero(), centre = part.pivot;
    Similarity body;  // its own scale and turn about `centre` (no translation)
    std::string how;
    if (anchors.empty()) {
      auto dp = displacement_at(part.pivot);
      if (!dp) return dp.error().with_context(context);
      t = *dp;
      how = "translated by the displacement at its pivot";
    } else {
      Eigen::Vector3d cf = Eigen::Vector3d::Zero(), ct = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < anchors.size(); ++i) cf += from[i], ct += to[i];
      cf /= double(anchors.size());
      ct /= double(anchors.size());
      centre = cf;
      t = ct - cf;
      if (anchors.size() >= 2) {
        // Its own similarity: Umeyama's for three points or more off one line; for two, the
        // scale of their distance and the least turn taking one direction onto the other.
        Similarity fit;
        if (anchors.size() >= 3) {
          Matrix a(static_cast<Eigen::Index>(anchors.size()), 3), b(a.rows(), 3);
          for (std::size_t i = 0; i < anchors.size(); ++i)
            a.row(Eigen::Index(i)) = (from[i] - cf).transpose(),
            b.row(Eigen::Index(i)) = (to[i] - ct).transpose();
          fit = fit_similarity(a, b);
        }
        if (fit.scale == 1 && fit.rotation.isIdentity()) {  // two points, or more on one line
          const Eigen::Vector3d u = from[1] - from[0], w = to[1] - to[0];
          if (u.norm() > 0 && w.norm() > 0) {
            fit.scale = w.norm() / u.norm();
            fit.rotation = Eigen::Quaterniond::FromTwoVectors(u, w).toRotationMatrix();
          }
        }
        const bool plausible = fit.scale >= 1 / kBodyScaleRange && fit.scale <= kBodyScaleRange &&
                               fit.degrees() <= kBodyTurnDegrees;
        if (plausible)
          body = {fit.scale, fit.rotation, Eigen::Vector3d::Zero()};
        else
          report.notes.push_back(
              fmt::format("rigid part {}: the points it holds ({}) would scale it by {:.3g} and turn it by "
                          "{:.3g} degrees "
                          "beyond the similarity (more than {} or {} degrees): it is translated only",
                          part.name, fmt::join(anchors, ", "), fit.scale, fit.degrees(), kBodyScaleRange,
                          kBodyTurnDegrees));
      }
      double spread = 0;
      for (std::size_t i = 0; i < anchors.size(); ++i)
        spread = std::max(spread, (to[i] - (ct + body(from[i] - cf))).norm());
      how = anchors.size() == 1
                ? "translated by the displacement of " + anchors[0]
                : fmt::format(
                      "scaled by {:.4g}, turned by {:.3g} degrees and translated onto the centroid of {}",
                      body.scale, body.degrees(), fmt::join(anchors, ", "));
      if (spread > options.tolerance * height) {
        for (const auto& id : anchors) rigid_inexact.push_back(id);
        report.notes.push_back(
            fmt::format("rigid part {} holds feature points {} whose displacements differ (by up "
                        "to {:.3g} beyond one similarity): it stays rigid, "
                        "so they land within that distance of their targets, not exactly",
                        part.name, fmt::join(anchors, ", "), spread));
      }
    }
    auto place = [&](const Eigen::Vector3d& p) -> Eigen::Vector3d { return centre + t + body(p - centre); };
    for (int v : part.vertices) m.mesh.V.row(v) = place(model.mesh.V.row(v).transpose()).transpose();
    part.pivot = place(part.pivot);
    report.body_maps.push_back(body.scale * body.rotation * report.similarity.scale *
                               report.similarity.rotation);
    report.rigid.push_back(fmt::format("{}: {}, {} vertices", part.name, how, part.vertices.size()));
  }
  // Pivots kept in FAP parameters (the jaw's).
  for (FapSemantics& s : m.fap) {
    auto px = s.params.find("pivot_x"), py = s.params.find("pivot_y"), pz = s.params.find("pivot_z");
    if (px == s.params.end() || py == s.params.end() || pz == s.params.end()) continue;
    const Eigen::Vector3d p(px->second, py->second, pz->second);
    auto dp = displacement_at(p);
    if (!dp) return dp.error().with_context(context);
    px->second = p.x() + dp->x();
    py->second = p.y() + dp->y();
    pz->second = p.z() + dp->z();
  }
  if (!m.mesh.V.allFinite())
    return make_error(ErrorCode::numerical, context + ": a reshaped vertex is not finite");
  report.cleared = clear_eyeballs(model, fdp, m);
  if (report.cleared > 0)
    report.notes.push_back(
        fmt::format("{} skin vertices the warp took into an eyeball went back out over it", report.cleared));
  Untangled untangled = untangle(model, fdp, m.mesh);
  // The untangling may take a lid back into an eyeball: cleared again, then untangled again.
  for (int again = 0; again < 3 && untangled.moved > 0; ++again) {
    const int cleared = clear_eyeballs(model, fdp, m);
    if (cleared == 0) break;
    report.cleared += cleared;
    const Untangled more = untangle(model, fdp, m.mesh);
    untangled.moved += more.moved;
    untangled.turned = more.turned;
  }
  report.untangled = untangled.moved;
  report.inverted_faces = untangled.turned;
  if (report.untangled > 0)
    report.notes.push_back(fmt::format(
        "{} vertices of faces the warp turned over were moved to turn them back", report.untangled));

  // Exact at every transmitted point.
  for (Eigen::Index i = 0; i < n; ++i) {
    const FdpPoint& p = fdp.points[static_cast<std::size_t>(i)];
    const double miss = (m.mesh.V.row(model.vertex_of(p.id)).transpose() - p.position).norm() / height;
    if (std::find(rigid_inexact.begin(), rigid_inexact.end(), p.id.str()) != rigid_inexact.end()) {
      report.rigid_max_miss = std::max(report.rigid_max_miss, miss);
      report.inexact.push_back(p.id);
      continue;
    }
    report.max_miss = std::max(report.max_miss, miss);
    if (miss > options.tolerance)
      return make_error(
          ErrorCode::numerical,
          fmt::format(
              "{}: feature point {} misses its target by {:.3g} head heights (expected at "
              "most {:.3g}){}",
              where(fdp, p), p.id.str(), miss, options.tolerance,
              report.notes.empty() ? std::string() : fmt::format("; {}", fmt::join(report.notes, "; "))));
  }
  if (auto f = given.fapu()) report.fapu_before = *f;
  auto fapu = m.fapu();
  if (!fapu) return fapu.error().with_context(context + ": the reshaped model's FAPU");
  report.fapu_after = *fapu;

  if (options.texture && fdp.has_texture()) {
    MultilevelRbfOptions to = mo;
    auto tex = calibrate_texture(m, fdp, to);
    if (!tex) return tex.error().with_context(context + ": texture");
    m.mesh.UV = std::move(tex->uv);
    m.mesh.uv_wraps_u = fdp.projection == TextureProjection::cylindrical;
    report.textured = true;
    report.texture_levels = tex->levels;
    report.texture_max_miss = tex->max_miss;
    report.uv_unfolded = tex->unfolded;
    report.uv_folds = tex->folds;
    if (tex->unfolded > 0)
      report.notes.push_back(
          fmt::format("texture: {} texture coordinates of faces the warp folded were moved to unfold them",
                      tex->unfolded));
    for (auto& note : tex->notes) report.notes.push_back("texture: " + note);
  }
  return out;
}

}  // namespace fae
