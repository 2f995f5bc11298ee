#pragma once
// The built-in head's outer skin as a signed distance field built from anatomical primitives
// (skull, face, jaw, chin, cheeks, neck, brow ridge, eye sockets and lids, nose, lips), and the
// layout of the parts inside it. Millimetres; origin between the pupils; standard frame.
#include <Eigen/Core>
#include <vector>

#include "fae/model/head.hpp"

namespace fae::head {

using Vec3 = Eigen::Vector3d;

struct Ellipsoid {
  Vec3 centre, radii;
};

// A tube along a polyline whose radius varies along it.
struct Tube {
  std::vector<Vec3> points;
  std::vector<double> radius;  // one per point
  Vec3 lo, hi;                 // bounding box grown by the largest radius
  // The centre curve's segments in runs of kRun, each with a sphere holding its points: a run
  // farther than the nearest point found so far is skipped (the distance stays exact).
  static constexpr std::size_t kRun = 8;
  std::vector<Vec3> run_centre;
  std::vector<double> run_radius;
  std::vector<Vec3> along;      // per segment: points[i + 1] - points[i]
  std::vector<double> length2;  // and its squared length
};

// Where things are, derived from the shape parameters.
struct Layout {
  HeadShape shape;
  // eyes
  double pupil_x;                   // 3.5.x
  double eye_radius;                // eyeball
  Vec3 eye_centre_l;                // left eyeball centre (+x)
  double iris_radius;               // iris radius on the eyeball surface (chord half-width)
  double pupil_radius;              // one third of the iris
  double lid_thickness;             // lid sphere radius - eye radius
  double eye_inner_x, eye_outer_x;  // corners 3.11 / 3.7 (left eye)
  // mouth
  double mouth_y;                             // stomion (2.2.y)
  double mouth_corner_x;                      // inner corners 2.4
  double mouth_z;                             // z of the lips' meeting line at the midline
  double upper_lip_height, lower_lip_height;  // vermilion heights at the midline
  // nose
  double nose_tip_y, nose_tip_z, subnasale_y;
  // jaw and chin
  double chin_y;   // menton
  Vec3 jaw_pivot;  // axis of the jaw through the condyles (x = 0 point of the axis)
  Vec3 spine_top;  // 7.1
  // ray origin of the head's parameterisation
  Vec3 origin;
  double neck_bottom_y;
  double hairline_y;
};

Layout make_layout(const HeadShape& shape);

class HeadShapeField {
 public:
  explicit HeadShapeField(const Layout& layout);
  // Signed distance (approximate, negative inside) to the skin.
  double operator()(const Vec3& p) const;
  // Its gradient (central differences).
  Vec3 gradient(const Vec3& p) const;
  // Moves p along the gradient onto the surface (a few Newton steps).
  Vec3 project(Vec3 p) const;

 private:
  Layout L_;
  Ellipsoid cranium_, face_, chin_, cheekbone_, cheek_, socket_, maxilla_, mandible_;
  Tube jaw_, neck_, brow_, bridge_, upper_lip_, lower_lip_, columella_;
  Ellipsoid nose_tip_, ala_, nostril_, philtrum_;
  double lid_radius_;
};

}  // namespace fae::head
