#include "head_surface.hpp"

#include <algorithm>
#include <cmath>

namespace fae::head {

double HeadSurface::lowest_elevation(double theta) {
  const double back = 0.5 * (1 - std::cos(theta));  // 0 at the front, 1 at the back
  return -1.36 + 0.62 * back;
}

double HeadSurface::elevation(double s, double theta) {
  if (s <= kEyeS) return lowest_elevation(theta) * (kEyeS - s) / (kEyeS - kNeckS);
  return (s - kEyeS) / (1.0 - kEyeS) * (M_PI / 2);
}

double HeadSurface::s_of_elevation(double e, double theta) {
  if (e <= 0) return kEyeS - e / lowest_elevation(theta) * (kEyeS - kNeckS);
  return kEyeS + e / (M_PI / 2) * (1.0 - kEyeS);
}

Ray HeadSurface::ray(double theta, double s) const {
  if (s >= kNeckS) {
    const double e = elevation(s, theta);
    return {L_.origin, {std::cos(e) * std::sin(theta), std::sin(e), std::cos(e) * std::cos(theta)}};
  }
  // Horizontal, from the height of the head's lowest ring at this azimuth down to the cut.
  const double e = lowest_elevation(theta);
  const Ray low{L_.origin, {std::cos(e) * std::sin(theta), std::sin(e), std::cos(e) * std::cos(theta)}};
  const double top = L_.origin.y() + std::max(cast(low), 0.0) * low.direction.y();
  const double u = std::max(s, 0.0) / kNeckS;  // 1 at the head, 0 at the cut
  Vec3 o = L_.origin;
  o.y() = L_.neck_bottom_y + u * (top - 1.0 - L_.neck_bottom_y);
  return {o, {std::sin(theta), 0.0, std::cos(theta)}};
}

double HeadSurface::cast(const Ray& r) const {
  double t = 330.0, prev = t;
  double d = field_(r.origin + t * r.direction);
  for (int it = 0; it < 4000 && t > 0; ++it) {
    if (d < 0) break;
    prev = t;
    t -= std::max(0.7 * d, 0.02);
    d = field_(r.origin + t * r.direction);
  }
  if (d >= 0) return -1;
  // The crossing between in (field < 0) and out (field >= 0) by regula falsi with the Illinois
  // modification (the bracket kept, superlinear): a few evaluations to 1e-9 units, where
  // halving took 40.
  double a = t, fa = d, b = prev, fb = field_(r.origin + prev * r.direction);
  for (int it = 0; it < 60 && std::abs(b - a) > 1e-9; ++it) {
    const double c = fb - fa != 0 ? b - fb * (b - a) / (fb - fa) : 0.5 * (a + b);
    const double fc = field_(r.origin + c * r.direction);
    if (fc == 0) return c;
    if ((fc < 0) != (fb < 0)) {
      a = b;
      fa = fb;
    } else {
      fa *= 0.5;
    }
    b = c;
    fb = fc;
  }
  return 0.5 * (a + b);
}

Vec3 HeadSurface::point(double theta, double s) const {
  const Ray r = ray(theta, s);
  const double t = cast(r);
  return r.origin + std::max(t, 0.0) * r.direction;
}

}  // namespace fae::head
