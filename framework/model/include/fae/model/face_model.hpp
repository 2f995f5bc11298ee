#pragma once
// A face model: a neutral mesh and its semantics (the paper's "wireframe semantics"): which
// vertex is each feature point, which parts are rigid and about which pivot they turn, and
// per FAP the vertices it moves (its domain), the vertices that bound that domain, the
// movement and weighting that generate its rule, and their parameters.
// The mesh is held in the standard frame (y up, z toward the viewer, x to the face's left);
// `orientation` records how the file's axes map to it.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fae/core/error.hpp"
#include "fae/core/fap_table.hpp"
#include "fae/core/fapu.hpp"
#include "fae/core/feature_point.hpp"
#include "fae/core/params.hpp"
#include "fae/mesh/mesh.hpp"

namespace fae {

// A body of the model that FAPs move as a whole: a solid (eyeball, teeth) turning about its
// pivot, or a body with FAPs of its own that others carry (the tongue rides on the jaw).
struct RigidPart {
  std::string name;                // "eye_l"
  bool rigid = true;               // false: it deforms under its own FAPs (the tongue)
  std::vector<std::string> parts;  // mesh parts it is made of: {"eye_l", "iris_l", "pupil_l"}
  Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
  std::vector<int> vertices;  // filled from parts when the model is loaded
};

// A body's radius: the median distance of its vertices (in `mesh`) from its pivot (an eyeball's
// iris and pupil, a few, sit off its sphere); 0 when it has none.
double body_radius(const Mesh& mesh, const RigidPart& body);

struct FapSemantics {
  bool defined = false;              // false: the model says nothing about this FAP
  std::string movement;              // movement plugin id ("" = FAE's default for the FAP)
  std::string weighting;             // weighting plugin id ("" = the decoder's choice)
  std::vector<int> domain;           // vertices the FAP moves, sorted
  std::vector<int> bounds;           // vertices that limit the domain, sorted
  std::vector<std::string> carries;  // rigid parts the FAP moves as a whole (the jaw: teeth_lower)
  Params params;
};

// How the mesh file's axes map to the standard frame: `up` and `front` name the file's axes
// ("+y", "-z", ...) that point up and toward the viewer.
struct Orientation {
  std::string up = "+y";
  std::string front = "+z";
  // Rotation taking file coordinates to the standard frame; error on a bad pair.
  Expected<Eigen::Matrix3d> rotation() const;
  bool is_identity() const { return up == "+y" && front == "+z"; }
};

struct FaceModel {
  std::string name;
  std::filesystem::path mesh_file;  // as the semantics file names it (relative to it)
  Mesh mesh;                        // in the standard frame
  Orientation orientation;
  std::array<int, kFeaturePointCount> feature_vertex;  // by feature_point_slot(); -1 = absent
  // By feature_point_slot(): < 0 for a point given (or absent); for a point estimated from the
  // others (fae semantics), its uncertainty, a distance in model units.
  std::array<double, kFeaturePointCount> feature_uncertainty;
  std::vector<RigidPart> rigid_parts;
  std::array<FapSemantics, kFapCount + 1> fap;  // by FAP number; [0] unused

  FaceModel() {
    feature_vertex.fill(-1);
    feature_uncertainty.fill(-1);
  }
  bool estimated(FeaturePointId id) const;  // an estimate, not a point given

  int vertex_of(FeaturePointId id) const;  // -1 when absent
  std::optional<Eigen::Vector3d> feature_point(FeaturePointId id) const;
  // The FAPU of the feature points. A head without eyeballs has no pupil points: 3.5 and 3.6 are
  // then the centres of the eye openings, the mean of the eye's corners and lid points it has
  // (3.7, 3.11, 3.1, 3.3, 3.9, 3.13 for the left eye; 3.8, 3.12, 3.2, 3.4, 3.10, 3.14 for the right;
  // at least both corners).
  Expected<Fapu> fapu() const;
  std::optional<Eigen::Vector3d> eye_opening_centre(bool left) const;
  const RigidPart* rigid_part(const std::string& name) const;
  // Vertices of the mesh parts named (all of a part's faces' vertices), sorted.
  std::vector<int> part_vertices(const std::vector<std::string>& part_names) const;
};

// The model's eyeballs: the rigid parts eye_l and eye_r that have vertices, each its pivot and
// body_radius() (those of radius 0 left out).
struct Eyeball {
  Eigen::Vector3d centre;
  double radius;
};
std::vector<Eyeball> eyeballs(const FaceModel& model);

// Whether a point moved along `axis` (0: x, 1: y) toward `direction`'s sign heads toward an eye: it
// lies within kNearEye ball radii of an eyeball's centre in x and y, and the move brings it nearer
// that centre along the axis. Where it does, translate_surface moves the skin straight rather than
// over the orbit (docs/movements.md).
inline constexpr double kNearEye = 2.5;
bool heads_toward_eye(std::span<const Eyeball> balls, const Eigen::Vector3d& point, int axis,
                      double direction);
inline bool heads_toward_eye(const FaceModel& model, const Eigen::Vector3d& point, int axis,
                             double direction) {
  return heads_toward_eye(eyeballs(model), point, axis, direction);
}

}  // namespace fae
