#include "head_skin.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <tuple>

namespace fae::head {
namespace {

// C1 bump: 1 at 0, 0 from 1 on, flat at both ends.
double bump(double t) {
  if (t >= 1) return 0;
  const double u = 1 - t;
  return u * u * u * (1 + 3 * t);
}

double wendland(double r) {
  if (r >= 1) return 0;
  const double u = 1 - r;
  return u * u * u * u * (4 * r + 1);
}

double wrap(double a) {
  while (a >= M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

template <class F>
double bisect(F&& f, double lo, double hi, int iterations = 60) {
  double flo = f(lo);
  for (int it = 0; it < iterations; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double fm = f(mid);
    if ((fm < 0) == (flo < 0)) {
      lo = mid;
      flo = fm;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// Upper or lower lid opening profile over u in [-1, 1] (inner corner -1, outer +1).
double lid_profile(double u, Side side) {
  if (std::abs(u) >= 1) return 0;
  return side == Side::upper ? std::pow(1 - u * u, 0.72) * (1 - 0.14 * u)
                             : std::pow(1 - u * u, 0.85) * (1 + 0.1 * u);
}

double mouth_shift(const Landmarks& lm, double theta, double s, Side side) {
  const double reach = 0.1;
  const double d = std::abs(s - lm.s_mouth);
  if (d >= reach) return 0;
  const double a = std::abs(theta);
  double shift = 0;
  if (!lm.mouth_line.empty()) {
    // The lip line is level out to the cheeks (5.1 is at the height of 8.3), then fades.
    const double beyond = a - Landmarks::kLineEnd;
    const double line = lm.mouth_line_at(std::min(a, Landmarks::kLineEnd));
    shift = beyond <= 0 ? line : line * bump(beyond / 0.35);
  }
  shift *= bump(d / reach);
  if (d == 0 && a < lm.theta_mouth && side != Side::none) {
    const double u = a / lm.theta_mouth;
    shift += (side == Side::upper ? 1 : -1) * lm.mouth_gap * std::sqrt(1 - u * u);
  }
  return shift;
}

double eye_shift(const Landmarks& lm, double theta, double s, Side side) {
  const double a = std::abs(theta);
  const double c = 0.5 * (lm.theta_eye_inner + lm.theta_eye_outer);
  const double h = 0.5 * (lm.theta_eye_outer - lm.theta_eye_inner);
  if (h <= 0) return 0;
  const double u = (a - c) / h;
  if (std::abs(u) >= 1) return 0;
  const double d = std::abs(s - lm.s_eye);
  if (d >= lm.eye_warp_reach) return 0;
  Side which = side;
  if (which == Side::none) which = s > lm.s_eye ? Side::upper : Side::lower;
  if (d == 0 && side == Side::none) return 0;  // the slit's corners and the ring beyond them
  const double open = which == Side::upper ? lm.eye_open_upper : lm.eye_open_lower;
  const double sign = which == Side::upper ? 1 : -1;
  return sign * open * lid_profile(u, which) * bump(d / lm.eye_warp_reach);
}

}  // namespace

double Landmarks::mouth_line_at(double theta) const {
  const double t = std::min(std::abs(theta), kMouthLineMax) / kMouthLineMax * double(mouth_line.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(t), mouth_line.size() - 2);
  const double f = t - double(i);
  return mouth_line[i] * (1 - f) + mouth_line[i + 1] * f;
}

double warped_s(const Landmarks& lm, double theta, double s, Side side) {
  return s + eye_shift(lm, theta, s, side) + mouth_shift(lm, theta, s, side);
}

Vec3 skin_point(const HeadSurface& surface, const Landmarks& lm, double theta, double s, Side side) {
  return surface.point(theta, warped_s(lm, theta, s, side));
}

double theta_for_x(const HeadSurface& surface, const Landmarks& lm, double s, Side side, double x, double lo,
                   double hi) {
  return bisect([&](double t) { return skin_point(surface, lm, t, s, side).x() - x; }, lo, hi, 50);
}

bool param_for_xy(const HeadSurface& surface, const Landmarks& lm, double x, double y, double& theta,
                  double& s) {
  for (int it = 0; it < 40; ++it) {
    const Vec3 p = skin_point(surface, lm, theta, s, Side::none);
    const Eigen::Vector2d r(p.x() - x, p.y() - y);
    if (r.norm() < 1e-7) return true;
    const double h = 1e-5;
    const Vec3 pt = skin_point(surface, lm, theta + h, s, Side::none);
    const Vec3 ps = skin_point(surface, lm, theta, s + h, Side::none);
    Eigen::Matrix2d J;
    J << (pt.x() - p.x()) / h, (ps.x() - p.x()) / h, (pt.y() - p.y()) / h, (ps.y() - p.y()) / h;
    Eigen::Vector2d step = J.fullPivLu().solve(r);
    if (!step.allFinite()) return false;
    const double n = step.norm();
    if (n > 0.05) step *= 0.05 / n;
    theta -= step.x();
    s -= step.y();
  }
  const Vec3 p = skin_point(surface, lm, theta, s, Side::none);
  return std::hypot(p.x() - x, p.y() - y) < 1e-4;
}

Landmarks find_landmarks(const HeadSurface& surface) {
  const Layout& L = surface.layout();
  Landmarks lm;
  lm.s_eye = HeadSurface::s_of_elevation(0.0);

  // Stomion: the deepest point of the crease between the lips on the midline.
  double best_e = -0.7, best_score = 1e30;
  for (double e = -0.95; e <= -0.45; e += 0.0005) {
    const Vec3 p = surface.point(0, HeadSurface::s_of_elevation(e));
    const Vec3 a = surface.point(0, HeadSurface::s_of_elevation(e - 0.004));
    const Vec3 b = surface.point(0, HeadSurface::s_of_elevation(e + 0.004));
    const bool crease = p.z() < a.z() && p.z() < b.z();
    const double score = std::abs(p.y() - L.mouth_y);
    if (crease && score < best_score) {
      best_score = score;
      best_e = e;
    }
  }
  lm.s_mouth = HeadSurface::s_of_elevation(best_e);
  const double stomion_y = surface.point(0, lm.s_mouth).y();

  // The mouth line: keep the lips' meeting line at the stomion's height out to the corners.
  lm.mouth_line.assign(64, 0.0);
  for (std::size_t k = 1; k < lm.mouth_line.size(); ++k) {
    const double th = Landmarks::kMouthLineMax * double(k) / double(lm.mouth_line.size() - 1);
    lm.mouth_line[k] = bisect([&](double ds) { return surface.point(th, lm.s_mouth + ds).y() - stomion_y; },
                              -0.08, 0.02, 50);
  }
  lm.theta_mouth = 1.0;  // while solving the corner, the line is followed all the way
  lm.theta_mouth = theta_for_x(surface, lm, lm.s_mouth, Side::none, L.mouth_corner_x, 0.02, 0.69);

  lm.theta_eye_inner = theta_for_x(surface, lm, lm.s_eye, Side::none, L.eye_inner_x, 0.02, 1.2);
  lm.theta_eye_outer = theta_for_x(surface, lm, lm.s_eye, Side::none, L.eye_outer_x, 0.02, 1.4);

  // Openings: the lid margins touch the iris, above and below the pupil (IRISD0 = iris).
  const double th_c =
      theta_for_x(surface, lm, lm.s_eye, Side::none, L.pupil_x, lm.theta_eye_inner, lm.theta_eye_outer);
  for (Side side : {Side::upper, Side::lower}) {
    const double target = side == Side::upper ? L.iris_radius : -L.iris_radius;
    double& open = side == Side::upper ? lm.eye_open_upper : lm.eye_open_lower;
    for (int it = 0; it < 4; ++it) {
      open = bisect(
          [&](double h) {
            open = h;
            lm.eye_warp_reach = std::max(0.05, 2.5 * h);
            return skin_point(surface, lm, th_c, lm.s_eye, side).y() - target;
          },
          side == Side::upper ? 0.0 : 0.0, 0.08, 50);
    }
  }
  // The lips: closed to a hair's breadth (set by build_skin from the ring spacing).
  lm.mouth_gap = 0;
  return lm;
}

int Skin::vertex(int i, int j, Side side) const {
  const int n = columns();
  i = ((i % n) + n) % n;
  if (j >= rings()) return pole_;
  const std::size_t k = static_cast<std::size_t>(j) * n + i;
  if (side == Side::upper && upper_[k] >= 0) return upper_[k];
  return grid_[k];
}

namespace {

// Knots over [lo, hi) with the given ones kept exactly and about `count` in all, spaced by
// `density` between them. Periodic: the interval after the last knot wraps to the first.
std::vector<double> place_knots(std::vector<double> forced, const std::function<double(double)>& density,
                                int count, double lo, double hi, bool periodic) {
  std::sort(forced.begin(), forced.end());
  forced.erase(
      std::unique(forced.begin(), forced.end(), [](double a, double b) { return std::abs(a - b) < 1e-9; }),
      forced.end());
  std::vector<double> ends = forced;
  if (periodic)
    ends.push_back(forced.front() + (hi - lo));
  else
    ends.push_back(hi);
  auto mass = [&](double a, double b) {
    const int n = 64;
    double m = 0;
    for (int k = 0; k < n; ++k) m += density(a + (b - a) * (k + 0.5) / n);
    return m * (b - a) / n;
  };
  double total = 0;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) total += mass(ends[k], ends[k + 1]);
  std::vector<double> knots;
  for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
    const double a = ends[k], b = ends[k + 1];
    const double m = mass(a, b);
    const int n = std::max(1, static_cast<int>(std::lround(count * m / total)));
    knots.push_back(a);
    // Inverse of the cumulative density within [a, b].
    const int steps = 256;
    double acc = 0;
    int next = 1;
    for (int q = 0; q < steps && next < n; ++q) {
      const double x0 = a + (b - a) * q / steps, x1 = a + (b - a) * (q + 1) / steps;
      const double dm = mass(x0, x1);
      while (next < n && acc + dm >= m * next / n) {
        const double f = (m * next / n - acc) / dm;
        knots.push_back(x0 + f * (x1 - x0));
        ++next;
      }
      acc += dm;
    }
  }
  if (periodic)
    for (double& k : knots) k = wrap(k);
  std::sort(knots.begin(), knots.end());
  return knots;
}

}  // namespace

Skin build_skin(const HeadSurface& surface, const Landmarks& landmarks, int target,
                const std::vector<SkinFeature>& features) {
  Skin skin;
  skin.landmarks = landmarks;
  Landmarks& lm = skin.landmarks;

  // Knot densities follow arc length on the surface (so that cells come out about square),
  // weighted toward the face.
  auto front_weight_theta = [](double t) { return 1.0 + 1.6 * std::exp(-(t / 0.75) * (t / 0.75)); };
  auto front_weight_s = [](double s) {
    if (s < HeadSurface::kNeckS) return 0.8;
    const double e = HeadSurface::elevation(s) + 0.15;
    return 1.0 + 1.6 * std::exp(-(e / 0.8) * (e / 0.8));
  };
  constexpr int samples = 720;
  std::vector<double> dtheta(samples), ds_len(samples);
  for (int k = 0; k < samples; ++k) {
    const double t = -M_PI + 2 * M_PI * (k + 0.5) / samples, h = 1e-4;
    double len = 0;
    for (double ring : {lm.s_eye, lm.s_mouth, 0.5 * (lm.s_eye + 1.0)})
      len += (surface.point(t + h, ring) - surface.point(t - h, ring)).norm() / (2 * h);
    dtheta[k] = len / 3 * front_weight_theta(t);
    const double sv = (k + 0.5) / samples;
    double lens = 0;
    for (double col : {0.0, M_PI / 2, M_PI})
      lens += (surface.point(col, std::min(1.0, sv + h)) - surface.point(col, std::max(0.0, sv - h))).norm() /
              (std::min(1.0, sv + h) - std::max(0.0, sv - h));
    ds_len[k] = lens / 3 * front_weight_s(sv);
  }
  const double Lt = std::accumulate(dtheta.begin(), dtheta.end(), 0.0) * 2 * M_PI / samples;
  const double Ls = std::accumulate(ds_len.begin(), ds_len.end(), 0.0) / samples;
  // Square cells: columns / rings = Lt / Ls, columns * rings = target.
  const int columns = std::max(16, static_cast<int>(std::lround(std::sqrt(target * Lt / Ls))));
  const int rings = std::max(10, static_cast<int>(std::lround(target / double(columns))));
  auto table = [](const std::vector<double>& d, double lo, double hi) {
    return [&d, lo, hi](double x) {
      const double u = std::clamp((x - lo) / (hi - lo) * samples - 0.5, 0.0, samples - 1.0);
      const auto i = std::min(static_cast<int>(u), samples - 2);
      const double f = u - i;
      return d[static_cast<std::size_t>(i)] * (1 - f) + d[static_cast<std::size_t>(i) + 1] * f;
    };
  };
  std::vector<double> theta_forced{0.0};
  for (const SkinFeature& f : features)
    if (f.knot) theta_forced.push_back(f.theta);
  std::vector<double> s_forced{0.0, lm.s_mouth, lm.s_eye};
  // Two features nearest the same grid point would share a vertex: each gets a column (or
  // ring) of its own, and the knots are placed again.
  for (int attempt = 0;; ++attempt) {
    skin.theta = place_knots(theta_forced, table(dtheta, -M_PI, M_PI), columns, -M_PI, M_PI, true);
    skin.s = place_knots(s_forced, table(ds_len, 0.0, 1.0), rings, 0.0, 1.0, false);
    auto nearest = [](const std::vector<double>& k, double x, bool periodic) {
      std::size_t best = 0;
      double bd = 1e30;
      for (std::size_t i = 0; i < k.size(); ++i) {
        const double d = periodic ? std::abs(wrap(k[i] - x)) : std::abs(k[i] - x);
        if (d < bd) bd = d, best = i;
      }
      return static_cast<int>(best);
    };
    std::map<std::tuple<int, int, int>, std::size_t> used;
    bool conflict = false;
    for (std::size_t fi = 0; fi < features.size(); ++fi) {
      const SkinFeature& f = features[fi];
      if (f.s >= 1.0) continue;  // the pole
      const auto key = std::make_tuple(nearest(skin.theta, f.theta, true), nearest(skin.s, f.s, false),
                                       static_cast<int>(f.side));
      auto [it, fresh] = used.emplace(key, fi);
      if (fresh) continue;
      const SkinFeature& g = features[it->second];
      const double e = f.s >= HeadSurface::kNeckS ? HeadSurface::elevation(f.s) : 0.0;
      // Both features get a grid line of their own in the direction they are apart.
      if (std::abs(wrap(f.theta - g.theta)) * std::cos(e) > std::abs(f.s - g.s) * 3.5) {
        theta_forced.push_back(f.theta);
        theta_forced.push_back(g.theta);
      } else {
        s_forced.push_back(f.s);
        s_forced.push_back(g.s);
      }
      conflict = true;
    }
    if (!conflict || attempt >= 12) break;
  }
  const int n = skin.columns(), m = skin.rings();
  auto column_of = [&](double th) {
    return static_cast<int>(
        std::min_element(skin.theta.begin(), skin.theta.end(),
                         [&](double a, double b) { return std::abs(a - th) < std::abs(b - th); }) -
        skin.theta.begin());
  };
  auto ring_of = [&](double s) {
    return static_cast<int>(
        std::min_element(skin.s.begin(), skin.s.end(),
                         [&](double a, double b) { return std::abs(a - s) < std::abs(b - s); }) -
        skin.s.begin());
  };
  const int jm = ring_of(lm.s_mouth), je = ring_of(lm.s_eye);
  skin.mouth = {jm, column_of(-lm.theta_mouth), column_of(lm.theta_mouth)};
  skin.eye_l = {je, column_of(lm.theta_eye_inner), column_of(lm.theta_eye_outer)};
  skin.eye_r = {je, column_of(-lm.theta_eye_outer), column_of(-lm.theta_eye_inner)};
  // Lips in contact: a gap of a quarter ring (at most 0.2 mm) keeps the two contours apart.
  {
    const double ring_gap = std::min(skin.s[jm + 1] - skin.s[jm], skin.s[jm] - skin.s[jm - 1]);
    const Vec3 a = surface.point(0, lm.s_mouth), b = surface.point(0, lm.s_mouth + 1e-4);
    const double mm_per_s = (b - a).norm() / 1e-4;
    lm.mouth_gap = std::min(0.25 * ring_gap, 0.1 / mm_per_s);
  }

  // Vertices.
  skin.grid_.assign(static_cast<std::size_t>(n) * m, -1);
  skin.upper_.assign(static_cast<std::size_t>(n) * m, -1);
  auto add = [&](int i, int j, Side side) {
    skin.vertices.push_back({skin.theta[i], skin.s[j], side, j});
    return static_cast<int>(skin.vertices.size()) - 1;
  };
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < n; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * n + i;
      const Slit* slit = nullptr;
      for (const Slit* sl : {&skin.mouth, &skin.eye_l, &skin.eye_r})
        if (sl->ring == j && sl->contains(i)) slit = sl;
      if (slit) {
        skin.grid_[k] = add(i, j, Side::lower);
        skin.upper_[k] = add(i, j, Side::upper);
      } else {
        skin.grid_[k] = add(i, j, Side::none);
      }
    }
  skin.vertices.push_back({0.0, 1.0, Side::none, m});
  skin.pole_ = static_cast<int>(skin.vertices.size()) - 1;

  // Features: each on the nearest free vertex of its kind; the grid is then warped so that the
  // vertex lands on the feature exactly.
  std::vector<char> taken(skin.vertices.size(), 0);
  std::vector<char> frozen(skin.vertices.size(), 0);  // slit copies and corners stay on their knots
  for (const Slit* sl : {&skin.mouth, &skin.eye_l, &skin.eye_r})
    for (int i = sl->first; i <= sl->last; ++i) {
      frozen[skin.vertex(i, sl->ring, Side::lower)] = 1;
      frozen[skin.vertex(i, sl->ring, Side::upper)] = 1;
    }
  for (int i = 0; i < n; ++i) frozen[skin.vertex(i, 0)] = 1;  // the neck cut
  frozen[skin.pole_] = 1;
  const double es = 3.5;  // radians of elevation per unit of s, to measure parameter distance
  auto pdist = [&](double t0, double s0, double t1, double s1) {
    const double c = std::cos(s0 >= HeadSurface::kNeckS ? HeadSurface::elevation(s0) : 0.0);
    return std::hypot(wrap(t1 - t0) * c, (s1 - s0) * es);
  };
  struct Move {
    int v;
    double dt, ds, radius;
  };
  std::vector<Move> moves;
  skin.feature_vertex.assign(features.size(), -1);
  for (std::size_t fi = 0; fi < features.size(); ++fi) {
    const SkinFeature& f = features[fi];
    const int i0 = column_of(f.theta), j0 = ring_of(f.s);
    int best = -1;
    double best_d = 1e30;
    if (f.s >= 1.0 && !taken[skin.pole_]) best = skin.pole_, best_d = 0;
    for (int j = std::max(0, j0 - 3); j <= std::min(m - 1, j0 + 3); ++j)
      for (int di = -3; di <= 3; ++di) {
        for (Side side : {Side::lower, Side::upper, Side::none}) {
          const int v = skin.vertex(i0 + di, j, side);
          const SkinVertex& sv = skin.vertices[v];
          if (taken[v] || sv.side != f.side) continue;
          if (f.side == Side::none && frozen[v] && !(std::abs(sv.theta - f.theta) < 1e-12 && sv.s == f.s))
            continue;
          const double d = pdist(sv.theta, sv.s, f.theta, f.s);
          if (d < best_d) {
            best_d = d;
            best = v;
          }
        }
      }
    if (best < 0) continue;  // reported by the caller: the feature has no vertex
    taken[best] = 1;
    skin.feature_vertex[fi] = best;
    const SkinVertex& sv = skin.vertices[best];
    const double dt = wrap(f.theta - sv.theta), ds = f.s - sv.s;
    if (std::abs(dt) < 1e-12 && std::abs(ds) < 1e-12) continue;
    if (frozen[best]) continue;
    // Support: a little more than two cells around the vertex.
    const int i = column_of(sv.theta);
    const double cell = std::max({pdist(skin.theta[(i + 1) % n], sv.s, sv.theta, sv.s),
                                  pdist(skin.theta[(i + n - 1) % n], sv.s, sv.theta, sv.s),
                                  pdist(sv.theta, skin.s[std::min(sv.ring + 1, m - 1)], sv.theta, sv.s),
                                  pdist(sv.theta, skin.s[std::max(sv.ring - 1, 0)], sv.theta, sv.s)});
    moves.push_back({best, dt, ds, 2.6 * cell});
  }
  if (!moves.empty()) {
    // Anchors: frozen vertices and other feature vertices near a move must not move.
    std::vector<Move> centres = moves;
    for (std::size_t v = 0; v < skin.vertices.size(); ++v) {
      if (!(frozen[v] || taken[v])) continue;
      bool is_move = false;
      for (const Move& mv : moves) is_move |= mv.v == static_cast<int>(v);
      if (is_move) continue;
      const SkinVertex& sv = skin.vertices[v];
      for (const Move& mv : moves) {
        const SkinVertex& c = skin.vertices[mv.v];
        if (pdist(sv.theta, sv.s, c.theta, c.s) < mv.radius) {
          centres.push_back({static_cast<int>(v), 0, 0, mv.radius});
          break;
        }
      }
    }
    const int k = static_cast<int>(centres.size());
    Eigen::MatrixXd A(k, k);
    Eigen::MatrixXd rhs(k, 2);
    for (int a = 0; a < k; ++a) {
      const SkinVertex& va = skin.vertices[centres[a].v];
      for (int b = 0; b < k; ++b) {
        const SkinVertex& vb = skin.vertices[centres[b].v];
        A(a, b) = wendland(pdist(va.theta, va.s, vb.theta, vb.s) / centres[b].radius);
      }
      rhs(a, 0) = centres[a].dt;
      rhs(a, 1) = centres[a].ds;
    }
    const Eigen::MatrixXd c = A.fullPivLu().solve(rhs);
    std::vector<SkinVertex> moved = skin.vertices;
    for (std::size_t v = 0; v < skin.vertices.size(); ++v) {
      if (frozen[v]) continue;
      const SkinVertex& sv = skin.vertices[v];
      double dt = 0, ds = 0;
      for (int b = 0; b < k; ++b) {
        const SkinVertex& vb = skin.vertices[centres[b].v];
        const double w = wendland(pdist(sv.theta, sv.s, vb.theta, vb.s) / centres[b].radius);
        dt += c(b, 0) * w;
        ds += c(b, 1) * w;
      }
      moved[v].theta = wrap(sv.theta + dt);
      // Vertices on a slit's ring stay on it (the lip line, the eye line).
      if (sv.ring != skin.mouth.ring && sv.ring != skin.eye_l.ring) moved[v].s = sv.s + ds;
    }
    skin.vertices = std::move(moved);
    // Exactly on target (the solve is exact up to rounding).
    for (std::size_t fi = 0; fi < features.size(); ++fi) {
      const int v = skin.feature_vertex[fi];
      if (v < 0 || frozen[v]) continue;
      skin.vertices[v].theta = features[fi].theta;
      skin.vertices[v].s = features[fi].s;
    }
  }

  // Cast.
  skin.position.resize(skin.vertices.size());
  for (std::size_t v = 0; v < skin.vertices.size(); ++v) {
    const SkinVertex& sv = skin.vertices[v];
    skin.position[v] = skin_point(surface, lm, sv.theta, sv.s, sv.side);
  }

  // Relaxation: rays meet parts of the surface at grazing angles (the sides of the nose, the
  // jaw) and sample them in slivers; a few rounds of tangential smoothing, each followed by a
  // projection back onto the surface, even the triangles out. Features, slits, the neck cut and
  // the crown stay where they are.
  {
    std::vector<char> fixed = frozen;
    for (int v : skin.feature_vertex)
      if (v >= 0) fixed[static_cast<std::size_t>(v)] = 1;
    const int rounds = target > 300000 ? 2 : 4;
    const HeadShapeField& field = surface.field();
    // Grid neighbours (the four around each vertex, on its own side of a slit).
    for (int round = 0; round < rounds; ++round) {
      std::vector<Vec3> next = skin.position;
      for (int j = 1; j + 1 < m; ++j)
        for (int i = 0; i < n; ++i)
          for (Side side : {Side::none, Side::upper}) {
            const int v = skin.vertex(i, j, side);
            if (side == Side::upper && v == skin.vertex(i, j)) continue;
            if (fixed[static_cast<std::size_t>(v)]) continue;
            const Side below = skin.vertices[v].side == Side::upper ? Side::upper : Side::none;
            const Side above = skin.vertices[v].side == Side::lower ? Side::lower : Side::none;
            const Vec3 avg =
                0.25 *
                (skin.position[skin.vertex(i - 1, j, skin.vertices[v].side)] +
                 skin.position[skin.vertex(i + 1, j, skin.vertices[v].side)] +
                 skin.position[skin.vertex(i, j - 1, below == Side::upper ? Side::none : Side::upper)] +
                 skin.position[skin.vertex(i, j + 1, above == Side::lower ? Side::none : Side::lower)]);
            const Vec3 p = skin.position[v];
            Vec3 g = field.gradient(p);
            if (g.squaredNorm() < 1e-12) continue;
            g.normalize();
            const Vec3 step = avg - p;
            const Vec3 q = field.project(p + 0.5 * (step - step.dot(g) * g));
            if (q.allFinite() && std::abs(field(q)) < 0.05) next[v] = q;
          }
      skin.position = std::move(next);
    }
  }

  // Faces: quads between rings (upper copies below, lower copies above), split along the
  // shorter diagonal; a fan to the pole. Counter-clockwise seen from outside.
  for (int j = 0; j + 1 < m; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = skin.vertex(i, j, Side::upper), b = skin.vertex(i + 1, j, Side::upper);
      const int c = skin.vertex(i + 1, j + 1, Side::lower), d = skin.vertex(i, j + 1, Side::lower);
      if ((skin.position[a] - skin.position[c]).squaredNorm() <=
          (skin.position[b] - skin.position[d]).squaredNorm()) {
        skin.faces.push_back({a, b, c});
        skin.faces.push_back({a, c, d});
      } else {
        skin.faces.push_back({a, b, d});
        skin.faces.push_back({b, c, d});
      }
    }
  for (int i = 0; i < n; ++i)
    skin.faces.push_back({skin.vertex(i, m - 1), skin.vertex(i + 1, m - 1), skin.pole_});
  return skin;
}

}  // namespace fae::head
