#include "head_surface.hpp"

#include <algorithm>
#include <cmath>

namespace fae::head {

double HeadSurface::elevation(double s) {
  return kLowestElevation + (s - kNeckS) / (1.0 - kNeckS) * (M_PI / 2 - kLowestElevation);
}

double HeadSurface::s_of_elevation(double e) {
  return kNeckS + (e - kLowestElevation) / (M_PI / 2 - kLowestElevation) * (1.0 - kNeckS);
}

Ray HeadSurface::ray(double theta, double s) const {
  double e = 0;
  Vec3 o = L_.origin;
  if (s >= kNeckS) {
    e = elevation(s);
  } else {
    const double u = std::max(s, 0.0) / kNeckS;  // 1 at the head, 0 at the neck cut
    e = kLowestElevation * u;
    o.y() = L_.neck_bottom_y + u * (L_.origin.y() - L_.neck_bottom_y);
  }
  return {o, {std::cos(e) * std::sin(theta), std::sin(e), std::cos(e) * std::cos(theta)}};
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
  double in = t, out = prev;  // field(in) < 0 <= field(out)
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (in + out);
    if (field_(r.origin + mid * r.direction) < 0)
      in = mid;
    else
      out = mid;
  }
  return 0.5 * (in + out);
}

Vec3 HeadSurface::point(double theta, double s) const {
  const Ray r = ray(theta, s);
  const double t = cast(r);
  return r.origin + std::max(t, 0.0) * r.direction;
}

}  // namespace fae::head
