#pragma once
// The calibration block (FAE paper §3.2, docs/calibration.md): reshape a face model so that its
// feature points land on those of an FDP. First the similarity (rotation, uniform scale,
// translation; Umeyama's least squares) from the model's feature points to the FDP's is applied to
// the whole model — skin, bodies, pivots, lengths in parameters — so that an FDP in any units,
// placement and orientation gives the same shape up to that similarity. Then a displacement field
// D = A + R, A the least-squares
// affine map of the model's feature points x_j onto the transmitted y_j (the global part) and R a
// multilevel RBF, sum_j w_j phi(|x - x_j| / rho), of what A leaves, so that D(x_j) = y_j - x_j
// exactly; every vertex x moves to x + D(x). Bodies apart from the skin (eyeballs, teeth, tongue,
// spine: the model's rigid_parts, whether or not their own FAPs bend them) move, after the
// similarity, as a whole by one translation — the displacement of the transmitted point they
// hold, or D at their pivot — or, holding several points, by the scale of their spread about
// their centroid and the translation onto it; they are never distorted. When a part's points
// differ beyond that (the quad head's tongue is of another shape) they cannot all land and are
// reported (CalibrationReport::inexact). Optionally the model gets
// texture coordinates: the FDP's projection of the reshaped model, warped by a 2D field of the
// same kind so the feature points land on the FDP's texture coordinates
// (fae/calibration/texture_calibration.hpp). Model units; the frame of fae/mesh/mesh.hpp.
#include <Eigen/Core>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "fae/calibration/fdp.hpp"
#include "fae/calibration/rbf_kernel.hpp"
#include "fae/core/error.hpp"
#include "fae/core/registry.hpp"
#include "fae/model/face_model.hpp"

namespace fae {

struct CalibrationOptions {
  // Kernels coarse to fine by level (the last repeats); for a single level the first is used.
  std::vector<std::shared_ptr<const RbfKernel>> kernels;
  std::vector<std::string> kernel_ids;  // their plugin ids, for messages (set by use_kernels)
  bool multilevel = true;      // false: one level through every point (always so for polyharmonic kernels)
  int max_levels = 0;          // > 0: at most this many levels
  int coarsest_size = 8;       // points of level 0 (farthest-point thinning)
  double support_factor = 4;   // rho_0 = support_factor * the fill distance of level 0
  double global_scale = 0.25;  // a global kernel's shape scale: this times a level's support
  bool texture = true;         // give the model texture coordinates when the FDP has them
  // Largest allowed miss at a transmitted point, in head heights (the model's vertical extent);
  // also how far apart the displacements of a rigid part's points may be before they are inexact.
  double tolerance = 1e-6;
};

// A similarity p -> scale * rotation * p + translation.
struct Similarity {
  double scale = 1;
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();
  Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return scale * (rotation * p) + translation; }
  double degrees() const;  // the rotation's angle
};
// The least-squares similarity taking the rows of `from` to those of `to` (Umeyama); a
// translation when there are fewer than 3 points, they lie on one line, or the fit is degenerate.
Similarity fit_similarity(const Eigen::MatrixXd& from, const Eigen::MatrixXd& to);

struct CalibrationReport {
  // The similarity from the model's feature points to the FDP's, applied to the whole model first:
  // fit_similarity's (a translation with fewer than 3 points or points on one line).
  Similarity similarity;
  double head_height = 0;          // of the model after the similarity (the FDP's units)
  int points = 0;                  // transmitted feature points used
  int levels = 0;                  // levels of the geometry fit
  std::vector<std::string> notes;  // fallbacks taken (constant polynomial, one level, ...), in order
  double max_miss = 0;             // largest |new position - target| of a transmitted point, head heights
  // Transmitted points on rigid parts holding several whose displacements differ: not exact by
  // design (the part stays rigid), excluded from max_miss; their largest miss, head heights.
  std::vector<FeaturePointId> inexact;
  double rigid_max_miss = 0;
  std::vector<std::string> rigid;  // one line per rigid part: how it was moved
  // Per rigid part (as the model's rigid_parts): the linear part of the map that moved it (the
  // similarity's scale * rotation, then its own similarity from the transmitted points it holds,
  // when it holds 2 or more): a vertex v goes to body_maps[i] * v + a translation of the part's.
  std::vector<Eigen::Matrix3d> body_maps;
  int cleared = 0;         // skin vertices moved back out of an eyeball (clear_eyeballs)
  int untangled = 0;       // free vertices moved to undo faces the warp turned over
  int inverted_faces = 0;  // faces whose normal turned by 90 degrees or more, after that
  Fapu fapu_before, fapu_after;
  // Texture (when done).
  bool textured = false;
  int texture_levels = 0;
  double texture_max_miss = 0;  // largest |uv - transmitted uv| of a feature point
  int uv_unfolded = 0;          // texture coordinates moved to unfold faces the warp folded
  int uv_folds = 0;             // faces still folded in the texture plane after that
};

// Undoes faces the warp turned over, moving only free vertices (not a transmitted feature point,
// not on a rigid part): each free vertex of such a face goes to the nearest position at which
// every face around it faces as it did (with a tenth of its area, scaled), and faces that stay
// turned over have their free vertices, and a ring wider each round, take their neighbours'
// mean displacement; at most 12 rounds (docs/calibration.md, "Untangling"). Part of calibrate();
// exposed for its tests.
struct Untangled {
  int moved = 0;   // free vertices moved
  int turned = 0;  // faces left turned over (normal against its normal before)
};
Untangled untangle(const FaceModel& model, const Fdp& fdp, Mesh& reshaped);

// Keeps the skin off the eyeballs (the bodies holding the pupils, 3.5 and 3.6, as the eyeball FAPs
// turn them): the warp moves an eyeball as a whole (with the similarity, then translated) and
// the lids around it as the field goes, which can take them into the ball. A free skin vertex (not a
// transmitted feature point) outside a ball before the warp and nearer its centre than
// r + min(k c, r / 10) after it (r the ball's radius after, the median distance of its vertices
// from its pivot; k its scale, r over the radius before; c the vertex's clearance before) goes
// back out to that distance, in the direction it had from the centre before the warp: the lids
// lie over the ball as they did and keep their thickness, up to a tenth of its radius
// (docs/calibration.md, "Eyelids").
// Returns how many vertices it moved. Part of calibrate(), before the untangling; exposed for
// its tests.
int clear_eyeballs(const FaceModel& model, const Fdp& fdp, FaceModel& reshaped);

// The model under the similarity: every vertex, the bodies' pivots, pivots and lengths kept in FAP
// parameters (pivot_x/y/z; radius, pupil_radius scaled). Its shape, bodies included, is unchanged
// up to the similarity.
FaceModel transformed(const FaceModel& model, const Similarity& similarity);

struct Calibration {
  FaceModel model;  // the reshaped model: new positions, pivots, UVs; same topology and semantics
  CalibrationReport report;
};

// The checks of an FDP against a model before any fit; errors name the feature point(s), the
// FDP's file and line: no points; a feature point the model does not have; two transmitted
// points that coincide, or two that are one vertex of the model; four or more transmitted points
// all on one plane when the model's are not (the face would be flattened); a point far outside
// the head (more than half a head height from where a similarity fit of the model's feature
// points to the other transmitted points puts it; with 6 points or more).
Expected<void> validate_fdp(const Fdp& fdp, const FaceModel& model);

// Validates, fits and applies. Errors: validation's, an empty kernel list, a fit that fails (a
// kernel whose system is singular for these points), a miss above the tolerance, a reshaped
// model without valid FAPU.
Expected<Calibration> calibrate(const FaceModel& model, const Fdp& fdp, const CalibrationOptions& options);

// Sets options.kernels (and kernel_ids) to the rbf_kernel plugins named, created from the
// registry; errors name an unknown id.
Expected<void> use_kernels(CalibrationOptions& options, const Registry& registry,
                           std::span<const std::string> ids);

// The model's vertical extent (largest minus smallest y of its vertices).
double head_height(const Mesh& mesh);

}  // namespace fae
