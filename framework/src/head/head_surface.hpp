#pragma once
// The skin's parameterisation: a point (theta, s) of the parameter domain names a ray, and the
// skin point is where that ray leaves the head. theta is the azimuth about the vertical axis
// (0 toward the viewer, positive toward the face's left); s runs from the neck cut (0) over the
// head to the crown (1). Above s_neck the rays fan out from one origin inside the skull; below,
// the origin slides down the neck and the rays turn horizontal.
#include "head_shape.hpp"

namespace fae::head {

struct Ray {
  Vec3 origin, direction;
};

class HeadSurface {
 public:
  static constexpr double kNeckS = 0.2;
  static constexpr double kLowestElevation = -1.22;  // rad, where the neck rays take over

  HeadSurface(const Layout& layout, const HeadShapeField& field) : L_(layout), field_(field) {}

  Ray ray(double theta, double s) const;
  // The skin point of (theta, s).
  Vec3 point(double theta, double s) const;
  // Elevation (from the head origin) of parameter s, for s >= kNeckS.
  static double elevation(double s);
  static double s_of_elevation(double elevation);
  // Distance of the first skin crossing along a ray from outside, or -1.
  double cast(const Ray& r) const;
  const HeadShapeField& field() const { return field_; }
  const Layout& layout() const { return L_; }

 private:
  const Layout& L_;
  const HeadShapeField& field_;
};

}  // namespace fae::head
