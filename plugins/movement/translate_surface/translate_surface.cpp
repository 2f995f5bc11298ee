// movement plugin translate_surface: translation on planes parallel to [X,Z] or [Y,Z] (the
// paper's second pre-defined movement), for the eyebrows 31-38 and the cheek lifts 41/42. The
// vertex moves by w_i * F * FAPU along x or y (the FAP's axis and sign) and its z follows an
// approximation of the neutral face surface, sampled from the neutral mesh, so brows and cheeks
// slide over the skull (docs/movements.md):
//   the surface is the sheet of the mesh the domain lies on: vertices whose normal faces the
//   viewer (n.z >= facing * |n|, default 0.2) reached from the domain through mesh edges, within
//   the band the domain sweeps; its height S(x, y) is the front-most z of the sheet's triangles
//   over (x, y);
//   along the feature point's path S is sampled every sigma/4 (sigma = `smoothing` x the domain's
//   mean edge length, default 0.25), gaps bridged linearly, held at the last sample beyond the
//   sheet, smoothed with a Gaussian of width sigma and interpolated with C1 cubics: the point
//   moves by d(F) = (s along the axis, S(s) - S(0) in z), s = F FAPU;
//   every vertex moves by its weight times that: w_i d(F). The feature point slides on the
//   surface; the skin around it moves parallel to it, as a translation does, so that a weight
//   field that keeps a translation from folding (fae/rules/reach.hpp) keeps this one too; skin
//   over an eyeball is brought forward onto it where the move would take it in (below); the values
//   that take the point toward an eye (fae::heads_toward_eye) move it straight, z unchanged.
// Tabulated; stage local.
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <optional>

#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "translate_surface";

// The front-most height of a set of triangles over (x, y), through a uniform grid of cells.
class FrontSurface {
 public:
  FrontSurface(const MatrixX3d& V, std::vector<Eigen::Vector3i> faces, double cell)
      : V_(V), faces_(std::move(faces)) {
    if (faces_.empty()) return;
    lo_ = hi_ = V.row(faces_[0][0]).head<2>().transpose();
    for (const auto& f : faces_)
      for (int k = 0; k < 3; ++k) {
        lo_ = lo_.cwiseMin(V.row(f[k]).head<2>().transpose());
        hi_ = hi_.cwiseMax(V.row(f[k]).head<2>().transpose());
      }
    cell_ = cell;
    // At most about 4M cells: coarser cells for a huge band.
    const Eigen::Vector2d extent = hi_ - lo_;
    while ((extent.x() / cell_ + 1) * (extent.y() / cell_ + 1) > 4e6) cell_ *= 2;
    nx_ = static_cast<int>(extent.x() / cell_) + 1;
    ny_ = static_cast<int>(extent.y() / cell_) + 1;
    std::vector<std::uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    auto each_cell = [&](const Eigen::Vector3i& f, const auto& visit) {
      Eigen::Vector2d a = V.row(f[0]).head<2>().transpose(), b = a;
      for (int k = 1; k < 3; ++k) {
        a = a.cwiseMin(V.row(f[k]).head<2>().transpose());
        b = b.cwiseMax(V.row(f[k]).head<2>().transpose());
      }
      const int x0 = cx(a.x()), x1 = cx(b.x()), y0 = cy(a.y()), y1 = cy(b.y());
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) visit(static_cast<std::size_t>(y) * nx_ + x);
    };
    for (const auto& f : faces_) each_cell(f, [&](std::size_t c) { ++count[c + 1]; });
    for (std::size_t c = 1; c < count.size(); ++c) count[c] += count[c - 1];
    start_.assign(count.begin(), count.end());
    members_.resize(count.back());
    for (std::size_t i = 0; i < faces_.size(); ++i)
      each_cell(faces_[i], [&](std::size_t c) { members_[count[c]++] = static_cast<std::uint32_t>(i); });
  }

  // The largest z of the triangles over (x, y), or nothing.
  std::optional<double> operator()(double x, double y) const {
    if (faces_.empty() || x < lo_.x() || y < lo_.y() || x > hi_.x() || y > hi_.y()) return std::nullopt;
    const std::size_t c = static_cast<std::size_t>(cy(y)) * nx_ + cx(x);
    std::optional<double> best;
    for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
      const Eigen::Vector3i& f = faces_[members_[k]];
      const Eigen::Vector3d a = V_.row(f[0]), b = V_.row(f[1]), d = V_.row(f[2]);
      const double det = (b.x() - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (b.y() - a.y());
      if (std::abs(det) < 1e-300) continue;
      const double u = ((x - a.x()) * (d.y() - a.y()) - (d.x() - a.x()) * (y - a.y())) / det;
      const double v = ((b.x() - a.x()) * (y - a.y()) - (x - a.x()) * (b.y() - a.y())) / det;
      const double eps = 1e-12;
      if (u < -eps || v < -eps || u + v > 1 + eps) continue;
      const double z = a.z() + u * (b.z() - a.z()) + v * (d.z() - a.z());
      if (!best || z > *best) best = z;
    }
    return best;
  }

 private:
  int cx(double x) const { return std::clamp(static_cast<int>((x - lo_.x()) / cell_), 0, nx_ - 1); }
  int cy(double y) const { return std::clamp(static_cast<int>((y - lo_.y()) / cell_), 0, ny_ - 1); }

  const MatrixX3d& V_;
  std::vector<Eigen::Vector3i> faces_;
  Eigen::Vector2d lo_{0, 0}, hi_{0, 0};
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_, members_;
};

// A vertex's height profile along its path: smoothed samples z_k at s = (k - K) * step,
// interpolated with Catmull-Rom cubics (C1), constant beyond the ends.
struct Profile {
  std::vector<double> z;
  double step = 1;
  int K = 0;
  double at(double s) const {
    if (z.empty()) return 0;
    const double t = s / step + K;
    const int last = static_cast<int>(z.size()) - 1;
    if (t <= 0) return z.front();
    if (t >= last) return z.back();
    const int k = static_cast<int>(t);
    const double u = t - k;
    auto Z = [&](int j) { return z[static_cast<std::size_t>(std::clamp(j, 0, last))]; };
    const double p0 = Z(k - 1), p1 = Z(k), p2 = Z(k + 1), p3 = Z(k + 2);
    return p1 + 0.5 * u * (p2 - p0 + u * (2 * p0 - 5 * p1 + 4 * p2 - p3 + u * (3 * (p1 - p2) + p3 - p0)));
  }
};

// Samples the surface along the line p + s * e (s = (k - K) * step), bridges gaps linearly,
// holds the ends, and smooths with a Gaussian of width sigma. Empty when nothing was hit.
Profile sample_profile(const FrontSurface& surface, const Eigen::Vector3d& p, int axis, double step, int K,
                       double sigma) {
  Profile out;
  out.step = step;
  out.K = K;
  const std::size_t n = static_cast<std::size_t>(2 * K + 1);
  std::vector<double> raw(n);
  std::vector<char> hit(n, 0);
  bool any = false;
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::Vector2d q = p.head<2>();
    q[axis] += (static_cast<double>(k) - K) * step;
    if (auto z = surface(q.x(), q.y())) {
      raw[k] = *z;
      hit[k] = 1;
      any = true;
    }
  }
  if (!any) return out;
  std::ptrdiff_t prev = -1;
  for (std::size_t k = 0; k < n; ++k) {
    if (!hit[k]) continue;
    if (prev < 0) {
      for (std::size_t j = 0; j < k; ++j) raw[j] = raw[k];  // before the sheet: held
    } else {
      for (std::size_t j = static_cast<std::size_t>(prev) + 1; j < k; ++j) {  // a gap: bridged
        const double t =
            double(j - static_cast<std::size_t>(prev)) / double(k - static_cast<std::size_t>(prev));
        raw[j] = raw[static_cast<std::size_t>(prev)] + t * (raw[k] - raw[static_cast<std::size_t>(prev)]);
      }
    }
    prev = static_cast<std::ptrdiff_t>(k);
  }
  for (std::size_t j = static_cast<std::size_t>(prev) + 1; j < n; ++j)
    raw[j] = raw[static_cast<std::size_t>(prev)];
  // Gaussian smoothing; the ends are held beyond the samples.
  const int half = static_cast<int>(std::ceil(3 * sigma / step));
  std::vector<double> kernel(static_cast<std::size_t>(2 * half + 1));
  double total = 0;
  for (int j = -half; j <= half; ++j) {
    const double x = j * step / sigma;
    total += kernel[static_cast<std::size_t>(j + half)] = std::exp(-0.5 * x * x);
  }
  out.z.resize(n);
  const int last = static_cast<int>(n) - 1;
  for (int k = 0; k <= last; ++k) {
    double s = 0;
    for (int j = -half; j <= half; ++j)
      s += kernel[static_cast<std::size_t>(j + half)] *
           raw[static_cast<std::size_t>(std::clamp(k + j, 0, last))];
    out.z[static_cast<std::size_t>(k)] = s / total;
  }
  return out;
}

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  const int axis = in.fap.axis();
  if (in.fap.is_rotation() || (axis != 0 && axis != 1))
    return error(
        kId, in, ErrorCode::invalid_argument,
        fmt::format("a translation on a plane parallel to [X,Z] or [Y,Z] needs a FAP along x or y (its "
                    "positive motion is {})",
                    to_string(in.fap.positive_motion)));
  auto unit = unit_of(kId, in, in.fap.unit);
  if (!unit) return unit.error();
  auto facing = real_param(kId, in, "facing", 0.2, -1, 1);
  if (!facing) return facing.error();
  auto smoothing = real_param(kId, in, "smoothing", 0.25, 0.01, 100);
  if (!smoothing) return smoothing.error();
  auto tab = tabulation(kId, in, 16, 2.0);
  if (!tab) return tab.error();
  const Mesh& mesh = in.model.mesh;
  const std::size_t nv = static_cast<std::size_t>(mesh.V.rows());
  if (in.adjacency.offsets.size() != nv + 1)
    return error(kId, in, ErrorCode::invalid_argument,
                 fmt::format("the adjacency has {} rows for a mesh of {} vertices",
                             static_cast<long>(in.adjacency.offsets.size()) - 1, nv));
  const std::size_t n = in.domain.size();
  if (n == 0) return finished(kId, in, start_rule(in, RuleKind::displacement, RuleStage::local));

  // Vertex normals (area-weighted), and which vertices face the viewer.
  auto valid = [&](int v) { return v >= 0 && static_cast<std::size_t>(v) < nv; };
  std::vector<Eigen::Vector3d> normal(nv, Eigen::Vector3d::Zero());
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (!valid(a) || !valid(b) || !valid(c)) continue;
    const Eigen::Vector3d nf =
        (mesh.V.row(b) - mesh.V.row(a)).cross(mesh.V.row(c) - mesh.V.row(a)).transpose();
    if (!nf.allFinite()) continue;
    for (int v : {a, b, c}) normal[static_cast<std::size_t>(v)] += nf;
  }
  auto faces_viewer = [&](int v) {
    const Eigen::Vector3d& nn = normal[static_cast<std::size_t>(v)];
    return nn.norm() > 0 && nn.z() >= *facing * nn.norm() && mesh.V.row(v).allFinite();
  };

  // The smoothing width: `smoothing` x the mean length of the domain's edges.
  std::vector<char> in_domain(nv, 0);
  for (int v : in.domain) in_domain[static_cast<std::size_t>(v)] = 1;
  double edge_sum = 0;
  std::size_t edges = 0;
  for (int v : in.domain)
    for (int u : in.adjacency.of(v))
      if (valid(u) && in_domain[static_cast<std::size_t>(u)] && u > v) {
        edge_sum += (mesh.V.row(u) - mesh.V.row(v)).norm();
        ++edges;
      }
  Eigen::Vector2d lo = mesh.V.row(in.domain[0]).head<2>().transpose(), hi = lo;
  for (int v : in.domain) {
    lo = lo.cwiseMin(mesh.V.row(v).head<2>().transpose());
    hi = hi.cwiseMax(mesh.V.row(v).head<2>().transpose());
  }
  const double size = std::max((hi - lo).maxCoeff(), 1e-9 * (1 + lo.norm()));
  const double sigma = std::max(*smoothing * (edges ? edge_sum / double(edges) : size / 8), 1e-6 * size);

  // The band the domain sweeps over the range (and its smoothing window), and the sheet in it.
  double speed = 0;  // the largest |ds/dF|
  for (float w : in.weights) speed = std::max(speed, double(w) * *unit);
  const double travel = speed * tab->range;
  Eigen::Vector2d band_lo = lo.array() - 4 * sigma, band_hi = hi.array() + 4 * sigma;
  band_lo[axis] -= travel;
  band_hi[axis] += travel;
  auto in_band = [&](int v) {
    const Eigen::Vector2d q = mesh.V.row(v).head<2>().transpose();
    return (q.array() >= band_lo.array()).all() && (q.array() <= band_hi.array()).all();
  };
  std::vector<char> sheet(nv, 0);
  std::vector<int> queue;
  for (int v : in.domain)
    if (faces_viewer(v) && in_band(v)) {
      sheet[static_cast<std::size_t>(v)] = 1;
      queue.push_back(v);
    }
  for (std::size_t q = 0; q < queue.size(); ++q)
    for (int u : in.adjacency.of(queue[q]))
      if (valid(u) && !sheet[static_cast<std::size_t>(u)] && faces_viewer(u) && in_band(u)) {
        sheet[static_cast<std::size_t>(u)] = 1;
        queue.push_back(u);
      }
  std::vector<Eigen::Vector3i> faces;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int a = mesh.F(f, 0), b = mesh.F(f, 1), c = mesh.F(f, 2);
    if (valid(a) && valid(b) && valid(c) && sheet[static_cast<std::size_t>(a)] &&
        sheet[static_cast<std::size_t>(b)] && sheet[static_cast<std::size_t>(c)])
      faces.emplace_back(a, b, c);
  }
  const FrontSurface surface(mesh.V, std::move(faces), std::max(sigma, size / 256));

  // The feature point's height profile along its path, every sigma / 4 (at most 2 x 4096 + 1
  // samples); every vertex moves by its weight times the feature point's displacement.
  const double point_rate = *unit * in.fap.sign();
  const double reach = std::abs(point_rate) * tab->range + 3 * sigma;
  const double step = std::max(sigma / 4, reach / 4096);
  const int K = static_cast<int>(std::ceil(reach / step));
  const Profile profile = sample_profile(surface, in.feature_point, axis, step, K, std::max(sigma, step));
  const double base = profile.at(0);
  std::vector<double> weight(n);
  for (std::size_t i = 0; i < n; ++i) weight[i] = double(in.weights[i]);
  // Skin over an eyeball slides on it: a vertex within kNearEye (2.5) ball radii of a ball's centre
  // that the move would take nearer the centre than min(radius, its neutral distance) (and in front
  // of it) is brought forward in z onto that sphere, its x and y as the move has them (the skin of
  // the lids, which a brow carries, passes over the ball, not into it).
  const std::vector<Eyeball> balls = eyeballs(in.model);
  std::vector<int> ball_of(n, -1);
  std::vector<double> clearance(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t b = 0; b < balls.size(); ++b) {
      const double d = (mesh.V.row(in.domain[i]).transpose() - balls[b].centre).norm();
      if (d < kNearEye * balls[b].radius)
        ball_of[i] = static_cast<int>(b), clearance[i] = std::min(balls[b].radius, d);
    }

  // A side of the path that heads toward an eye moves straight (fae::heads_toward_eye): there the
  // skin comes down over the lid and bunches in front of it; the surface beyond is the orbit's
  // wall, which it does not follow into the socket (a brow lowered 300 ENS dived 19 mm into it on
  // the built-in head, and folded the lid's skin).
  const std::array<bool, 2> straight{heads_toward_eye(balls, in.feature_point, axis, -point_rate),
                                     heads_toward_eye(balls, in.feature_point, axis, point_rate)};
  auto dz = [&](double F) {
    if (profile.z.empty() || F == 0 || straight[F > 0 ? 1 : 0]) return 0.0;
    return profile.at(point_rate * F) - base;
  };
  auto interval_error = [&](double a, double b) {
    const double za = dz(a), zb = dz(b);
    double worst = 0;
    for (double s : kErrorSamples)
      worst = std::max(worst, std::abs(za + s * (zb - za) - dz(a + s * (b - a))));
    return worst;
  };
  const std::vector<double> borders = tabulation_borders(*tab, *unit, interval_error);

  Rule rule = start_rule(in, RuleKind::displacement, RuleStage::local);
  tabulate(rule, borders, n, [&](double F, std::vector<double>& out) {
    const double along = point_rate * F, z = dz(F);
    for (std::size_t i = 0; i < n; ++i) {
      out[3 * i + 0] = axis == 0 ? weight[i] * along : 0.0;
      out[3 * i + 1] = axis == 1 ? weight[i] * along : 0.0;
      out[3 * i + 2] = weight[i] * z;
      if (ball_of[i] < 0) continue;
      const Eyeball& b = balls[static_cast<std::size_t>(ball_of[i])];
      const Eigen::Vector3d p =
          mesh.V.row(in.domain[i]).transpose() + Eigen::Vector3d(out[3 * i], out[3 * i + 1], out[3 * i + 2]);
      const Eigen::Vector3d r = p - b.centre;
      const double c2 = clearance[i] * clearance[i], across = r.x() * r.x() + r.y() * r.y();
      if (r.squaredNorm() >= c2 || across >= c2 || r.z() < 0) continue;
      out[3 * i + 2] += b.centre.z() + std::sqrt(c2 - across) - p.z();
    }
  });
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(translate_surface,
                    "translation along x or y over the neutral surface (z sampled from the mesh)", make_rule)
