#include "head_shape.hpp"

#include <algorithm>
#include <cmath>

namespace fae::head {
namespace {

double smin(double a, double b, double k) {
  const double h = std::max(k - std::abs(a - b), 0.0) / k;
  return std::min(a, b) - h * h * k * 0.25;
}
double smax(double a, double b, double k) { return -smin(-a, -b, k); }

// Distance bound of an ellipsoid (exact on the surface, good near it).
double sd(const Ellipsoid& e, const Vec3& p) {
  const Vec3 q = p - e.centre;
  const double k0 = q.cwiseQuotient(e.radii).norm();
  const double k1 = q.cwiseQuotient(e.radii.cwiseProduct(e.radii)).norm();
  if (k1 < 1e-12) return -e.radii.minCoeff();
  return k0 * (k0 - 1.0) / k1;
}

// A lower bound of the distance to the ellipsoid, cheap: to skip far primitives.
double bound(const Ellipsoid& e, const Vec3& p) { return (p - e.centre).norm() - e.radii.maxCoeff(); }

// Distance to the centre curve (the polyline's nearest point) minus the radius there: no creases
// or bulges at the joints of the polyline.
double sd(const Tube& t, const Vec3& p) {
  double best = 1e30, radius = 0;
  const std::size_t segments = t.points.size() - 1, runs = t.run_centre.size();
  auto visit = [&](std::size_t run) {
    const std::size_t end = std::min(segments, (run + 1) * Tube::kRun);
    for (std::size_t i = run * Tube::kRun; i < end; ++i) {
      const Vec3& a = t.points[i];
      const Vec3& ab = t.along[i];
      const double len2 = t.length2[i];
      const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
      const double d2 = (p - (a + u * ab)).squaredNorm();
      if (d2 < best) {
        best = d2;
        radius = t.radius[i] + u * (t.radius[i + 1] - t.radius[i]);
      }
    }
  };
  // The nearest run first, then the others that could hold a nearer point.
  auto gap = [&](std::size_t run) { return (p - t.run_centre[run]).norm() - t.run_radius[run]; };
  std::size_t nearest = 0;
  double nearest_gap = gap(0);
  for (std::size_t run = 1; run < runs; ++run) {
    const double g = gap(run);
    if (g < nearest_gap) nearest_gap = g, nearest = run;
  }
  visit(nearest);
  for (std::size_t run = 0; run < runs; ++run) {
    if (run == nearest) continue;
    const double g = gap(run);
    if (g > 0 && g * g > best) continue;
    visit(run);
  }
  return std::sqrt(best) - radius;
}

double bound(const Tube& t, const Vec3& p) {
  const Vec3 d = (t.lo - p).cwiseMax(p - t.hi).cwiseMax(Vec3::Zero());
  return d.norm();
}

// A tube through control points (Catmull-Rom, `per_span` samples a span), radius likewise.
Tube make_tube(const std::vector<Vec3>& ctrl, const std::vector<double>& radius, int per_span = 20) {
  Tube t;
  const int n = static_cast<int>(ctrl.size());
  auto at = [&](int i) { return ctrl[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]; };
  auto rat = [&](int i) { return radius[static_cast<std::size_t>(std::clamp(i, 0, n - 1))]; };
  for (int i = 0; i + 1 < n; ++i) {
    for (int k = 0; k < per_span; ++k) {
      const double u = double(k) / per_span, u2 = u * u, u3 = u2 * u;
      const double w0 = -0.5 * u3 + u2 - 0.5 * u, w1 = 1.5 * u3 - 2.5 * u2 + 1.0,
                   w2 = -1.5 * u3 + 2.0 * u2 + 0.5 * u, w3 = 0.5 * u3 - 0.5 * u2;
      t.points.push_back(w0 * at(i - 1) + w1 * at(i) + w2 * at(i + 1) + w3 * at(i + 2));
      t.radius.push_back(std::max(0.1, w0 * rat(i - 1) + w1 * rat(i) + w2 * rat(i + 1) + w3 * rat(i + 2)));
    }
  }
  t.points.push_back(ctrl.back());
  t.radius.push_back(radius.back());
  const double rmax = *std::max_element(t.radius.begin(), t.radius.end());
  t.lo = t.hi = t.points[0];
  for (const Vec3& q : t.points) {
    t.lo = t.lo.cwiseMin(q);
    t.hi = t.hi.cwiseMax(q);
  }
  t.lo.array() -= rmax;
  t.hi.array() += rmax;
  const std::size_t segments = t.points.size() - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    t.along.push_back(t.points[i + 1] - t.points[i]);
    t.length2.push_back(t.along.back().squaredNorm());
  }
  for (std::size_t first = 0; first < segments; first += Tube::kRun) {
    const std::size_t last = std::min(segments, first + Tube::kRun);  // the run's last point
    Vec3 lo = t.points[first], hi = lo;
    for (std::size_t i = first; i <= last; ++i) {
      lo = lo.cwiseMin(t.points[i]);
      hi = hi.cwiseMax(t.points[i]);
    }
    const Vec3 centre = 0.5 * (lo + hi);
    double r = 0;
    for (std::size_t i = first; i <= last; ++i) r = std::max(r, (t.points[i] - centre).norm());
    t.run_centre.push_back(centre);
    t.run_radius.push_back(r);
  }
  return t;
}

}  // namespace

Layout make_layout(const HeadShape& s) {
  Layout L;
  L.shape = s;
  L.pupil_x = 31.5 * s.eye_spacing;
  L.eye_radius = 12.0;
  L.eye_centre_l = {L.pupil_x, 0.0, -L.eye_radius};
  L.iris_radius = 5.9;
  L.pupil_radius = L.iris_radius / 3.0;
  L.lid_thickness = 1.3;
  L.eye_inner_x = L.pupil_x - 14.5;
  L.eye_outer_x = L.pupil_x + 14.5;
  L.mouth_y = -66.0;
  L.mouth_corner_x = 23.0 * std::sqrt(s.face_width);
  L.mouth_z = 12.0;
  L.upper_lip_height = 7.5 * (0.75 + 0.25 * s.lip_fullness);
  L.lower_lip_height = 9.5 * (0.75 + 0.25 * s.lip_fullness);
  L.nose_tip_y = -32.0 * s.nose;
  L.nose_tip_z = 29.0 * s.nose;
  L.subnasale_y = -47.0 - 5.0 * (s.nose - 1.0);
  L.chin_y = -114.0 - 6.0 * (s.jaw - 1.0);
  L.jaw_pivot = {0.0, -18.0, -78.0};
  L.spine_top = {0.0, -40.0, -95.0};
  L.origin = {0.0, 0.0, -70.0};
  L.neck_bottom_y = -190.0;
  L.hairline_y = 66.0;
  return L;
}

HeadShapeField::HeadShapeField(const Layout& L) : L_(L) {
  const HeadShape& s = L.shape;
  const double fw = s.face_width, jw = s.jaw, nz = s.nose, lf = s.lip_fullness, es = s.eye_spacing;
  cranium_ = {{0, 25, -88}, {76 * fw, 95, 94}};
  face_ = {{0, -35, -47}, {57 * fw, 45, 50}};
  maxilla_ = {{0, -57, -7}, {25 * std::sqrt(fw), 15, 16}};
  mandible_ = {{0, -86, -13}, {30 * jw, 16, 15}};
  chin_ = {{0, -101 - 6 * (jw - 1), 0}, {15 * jw, 13 * jw, 11 * jw}};
  cheekbone_ = {{48 * fw, -8, -27}, {19 * fw, 10, 19}};
  cheek_ = {{34 * fw, -46, -22}, {17 * fw, 19, 13}};
  socket_ = {{L.pupil_x, 2, -2}, {16.5, 11.5, 11.5}};
  lid_radius_ = L.eye_radius + L.lid_thickness;

  const double gx = 47 * fw * (0.8 + 0.2 * jw);
  jaw_ = make_tube({{-gx + 1, -22, -82},
                    {-gx, -80, -72},
                    {-33 * jw, -101, -21},
                    {0, -106 - 6 * (jw - 1), -4},
                    {33 * jw, -101, -21},
                    {gx, -80, -72},
                    {gx - 1, -22, -82}},
                   {8, 9.5, 9.5, 9.5, 9.5, 9.5, 8});
  neck_ = make_tube({{0, -60, -92}, {0, -150, -93}, {0, -240, -92}}, {58 * std::sqrt(fw), 57, 60}, 2);
  brow_ = make_tube(
      {{-56 * fw, 14, -30}, {-33 * es, 17.5, 2}, {0, 13, 9}, {33 * es, 17.5, 2}, {56 * fw, 14, -30}},
      {5, 6, 6.5, 6, 5});
  bridge_ = make_tube({{0, 3, 6.5}, {0, -12 * nz, 14 * nz}, {0, -26 * nz, 22 * nz}}, {5.0, 5.2, 6.5}, 6);
  nose_tip_ = {{0, L.nose_tip_y, L.nose_tip_z - 9}, {9, 8, 9}};
  ala_ = {{13.5, -42, 5 + 3 * (nz - 1)}, {8, 7, 8.5}};
  nostril_ = {{6.5, -45.0, 12 + 6 * (nz - 1)}, {3.6, 2.0, 6}};
  columella_ =
      make_tube({{0, L.nose_tip_y - 6, L.nose_tip_z - 7}, {0, L.subnasale_y + 1, 13}}, {3.4, 3.0}, 4);
  philtrum_ = {{0, -57, 12.5}, {4, 8, 2.5}};

  // Lips: two tubes along the mouth arc that meet at the stomion line with a crease.
  std::vector<Vec3> up, lo;
  std::vector<double> ur, lr;
  const double xc = L.mouth_corner_x + 1.5;
  for (int i = -4; i <= 4; ++i) {
    const double u = i / 4.0, x = u * xc, taper = 1 - u * u;
    const double arc = -0.021 * x * x / std::sqrt(fw);
    up.push_back({x, L.mouth_y + 3.0 * lf * taper + 0.6, L.mouth_z - 3.6 * lf + arc});
    ur.push_back(0.8 + 3.2 * lf * std::sqrt(taper));
    lo.push_back({x, L.mouth_y - 4.0 * lf * taper - 0.4, L.mouth_z - 4.6 * lf + arc});
    lr.push_back(0.8 + 4.0 * lf * std::sqrt(taper));
  }
  upper_lip_ = make_tube(up, ur, 10);
  lower_lip_ = make_tube(lo, lr, 10);
}

double HeadShapeField::operator()(const Vec3& p) const {
  // Mirror: features of the face's left (+x) serve both sides.
  const Vec3 m{std::abs(p.x()), p.y(), p.z()};
  double d = sd(cranium_, p);
  d = smin(d, sd(face_, p), 26);
  if (bound(maxilla_, p) < d + 10) d = smin(d, sd(maxilla_, p), 10);
  if (bound(mandible_, p) < d + 20) d = smin(d, sd(mandible_, p), 20);
  if (bound(jaw_, p) < d + 14) d = smin(d, sd(jaw_, p), 14);
  if (bound(chin_, p) < d + 12) d = smin(d, sd(chin_, p), 12);
  if (bound(cheekbone_, m) < d + 16) d = smin(d, sd(cheekbone_, m), 16);
  if (bound(cheek_, m) < d + 16) d = smin(d, sd(cheek_, m), 16);
  if (bound(neck_, p) < d + 34) d = smin(d, sd(neck_, p), 34);
  if (bound(brow_, p) < d + 9) d = smin(d, sd(brow_, p), 9);
  // Eye socket, then the lids over the eyeball.
  if (bound(socket_, m) < 7) d = smax(d, -sd(socket_, m), 7);
  const double lid = (m - L_.eye_centre_l).norm() - lid_radius_;
  if (lid < d + 3) d = smin(d, lid, 3);
  // Nose.
  double n = sd(bridge_, p);
  n = smin(n, sd(nose_tip_, p), 5);
  n = smin(n, sd(columella_, p), 3);
  n = smin(n, sd(ala_, m), 4);
  if (n < d + 5) d = smin(d, n, 5);
  if (bound(nostril_, m) < 1.5) d = smax(d, -sd(nostril_, m), 1.5);
  if (bound(philtrum_, p) < 2) d = smax(d, -sd(philtrum_, p), 2.0);
  // Lips, with a crease between them.
  if (bound(upper_lip_, p) < d + 4 || bound(lower_lip_, p) < d + 4) {
    const double lips = smin(sd(upper_lip_, p), sd(lower_lip_, p), 0.8);
    d = smin(d, lips, 3.5);
  }
  return d;
}

Vec3 HeadShapeField::gradient(const Vec3& p) const {
  const double h = 0.02;
  Vec3 g;
  for (int k = 0; k < 3; ++k) {
    Vec3 a = p, b = p;
    a[k] += h;
    b[k] -= h;
    g[k] = ((*this)(a) - (*this)(b)) / (2 * h);
  }
  return g;
}

Vec3 HeadShapeField::project(Vec3 p) const {
  for (int it = 0; it < 3; ++it) {
    const Vec3 g = gradient(p);
    const double g2 = g.squaredNorm();
    if (g2 < 1e-12) break;
    p -= (*this)(p) / g2 * g;
  }
  return p;
}

}  // namespace fae::head
