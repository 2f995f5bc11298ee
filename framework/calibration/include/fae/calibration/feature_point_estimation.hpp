#pragma once
// Feature points of a foreign head: the wrong ones set aside, the missing ones estimated
// (docs/formats/semantics.md, "Estimated feature points"). A real head's feature-point file has
// 20 to 45 of the 84 points, some placeholders, some never placed (behind the head, below the
// chin). The reference head (the built-in one) has all 84: a similarity of its points onto the
// given ones finds the given points far from where the others put them; the reference is then
// calibrated onto the points kept (the similarity, then the RBF warp: fae/calibration/calibration.hpp)
// and each missing point is carried over to the nearest free vertex of the target where the
// warped reference has it (a point of the eye's margin or of the inner lip contour onto the border
// of the opening there, when the head has one within a quarter of the eye's or mouth's width): on the skin
// for a point of the skin, on a body of the target's own (an eyeball, the teeth, the tongue) for a point of
// such a body; a body the target does not have leaves its points out (the FAPs of an eyeball or a tongue then
// do not apply; the pupils are the eye openings' centres for the FAPU: FaceModel::fapu).
#include <string>
#include <vector>

#include "fae/calibration/calibration.hpp"
#include "fae/model/face_model.hpp"
#include "fae/model/model_io.hpp"

namespace fae {

struct FeaturePointEstimate {
  FeaturePointId id;
  int vertex = -1;
  double uncertainty = 0;  // model units: see estimate_feature_points
  double snap = 0;         // distance from the warped reference point to the vertex taken
  std::string refined_on;  // "the eye opening's border", ...: where the target's geometry put it
};

struct FeaturePointEstimation {
  std::vector<SetAsideFeaturePoint> set_aside;  // given, but far from where the others put them
  std::vector<FeaturePointEstimate> estimated;
  std::vector<std::string> not_estimated;  // one line each: a point of a body the head does not have
  int kept = 0;                            // given points used
  Similarity placed;                       // of the reference's points onto the target's kept
  double typical_residual = 0;             // median distance of a given point from where the others put it
};

struct EstimationOptions {
  // A given point farther than this from where the others put it (leave one out, the similarity
  // of the reference's points onto the rest), in head heights of the reference so placed, is set
  // aside. Faces differ from the reference by a few hundredths; a point never placed, by tenths.
  double outlier_head_heights = 0.15;
  bool set_aside_outliers = true;  // false: a far point is an error naming it (fae semantics --strict)
  bool estimate = true;            // false: only set aside; leave the missing points missing
  CalibrationOptions calibration;  // kernels etc. (texture is not used)
};

// The points the estimation needs at the least: the chin (2.1), the mouth corners (8.3, 8.4), the
// nose tip (9.3) and two of the eye points (3.1 .. 3.4, 3.7 .. 3.14).
std::vector<FeaturePointId> estimation_needs(const FaceModel& target);

// Sets aside the far points of `target` (removing them) and estimates every point it lacks that
// `reference` has and the target has a place for; marks the estimates in
// target.feature_uncertainty. The uncertainty of an estimate is its snap distance plus the typical
// residual (how much the face differs from the reference at the points given). `source` names the
// feature-point file in messages. Errors: fewer than the needed points (estimation_needs), a far
// point with set_aside_outliers false, a calibration that fails.
Expected<FeaturePointEstimation> estimate_feature_points(FaceModel& target, const FaceModel& reference,
                                                         const EstimationOptions& options,
                                                         const std::string& source = "feature points");

}  // namespace fae
