#pragma once
// The 68 MPEG-4 Facial Animation Parameters, as the project's own table built from the facts
// of the standard (../shared/spec/faps.csv; checked against a data copy by fap_table_test).
// FAPs are numbered 1..68 everywhere in FAE: FAP 3 is open_jaw.
#include <array>
#include <optional>
#include <span>
#include <string_view>

#include "fae/core/feature_point.hpp"

namespace fae {

inline constexpr int kFapCount = 68;
// One value per FAP, by FAP number, in the FAP's FAPU; [0..2] unused (FAP 1 and 2 are high level).
using FapValues = std::array<double, kFapCount + 1>;
inline constexpr int kFirstLowLevelFap = 3;

enum class FapuKind { none, irisd, es, ens, mns, mw, au };
enum class Direction { none, unidirectional, bidirectional };
// Positive motion, in the face's own frame: left = +x, up = +y, forward = +z. Rotations are
// positive about +x (pitch: gaze turns down), +y (yaw: gaze turns left), +z (roll: top of
// the head toward the face's right).
enum class Motion { none, up, down, left, right, forward, growing, concave_upward };

const char* to_string(FapuKind unit);
const char* to_string(Motion motion);

struct FapInfo {
  int number;
  const char* name;
  const char* description;
  FapuKind unit;
  Direction direction;
  Motion positive_motion;
  FeaturePointId feature_point;         // the point it moves, or the rotation pivot
  FeaturePointId second_feature_point;  // FAP 47 (tongue roll) also moves 6.4; else invalid
  bool feature_point_is_pivot;          // eyeball and head rotations: the point is the centre
  int fdp_group;                        // feature-point group, 0 for FAP 1/2
  int quant_step;                       // QP; coded step = QP * fap_quant
  int mask_group;                       // 1..10, the bitstream's FAP group
  int intra_max_quantized;              // reference codec's default symmetric I range
  int inter_max_quantized;              // ... and P range (quantised units)

  bool is_rotation() const { return unit == FapuKind::au; }
  // Default range in FAPU: intra_max_quantized * quant_step (0 for FAP 1/2).
  double default_range_fapu() const { return double(intra_max_quantized) * quant_step; }
  // Unit axis of a translation (0 x, 1 y, 2 z) and its sign; axis -1 when the motion is not
  // a translation along one axis.
  int axis() const;
  int sign() const;
};

// Indexed 0..67 for FAP 1..68.
std::span<const FapInfo, kFapCount> fap_table();
// FAP n (1..68). Precondition: 1 <= n <= 68.
const FapInfo& fap_info(int number);

// A FAP's mirror across the face's midline (raise_l_i_eyebrow <-> raise_r_i_eyebrow) and the sign
// that makes "the mirror at sign x v" the mirror image of "the FAP at v" (-1 for the eyeballs'
// yaw); fap 0 for a FAP of the midline (open_jaw, head_yaw, ...).
struct FapMirror {
  int fap = 0;
  int sign = 1;
};
FapMirror fap_mirror(int number);
std::optional<int> fap_by_name(std::string_view name);

// The first and one-past-last FAP number of mask group g (1..10), as the bitstream groups them.
struct FapRange {
  int first;
  int end;
};
FapRange fap_mask_group(int group);

}  // namespace fae
