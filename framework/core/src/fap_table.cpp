#include "fae/core/fap_table.hpp"

#include <algorithm>
#include <cassert>
#include <string_view>

namespace fae {
namespace {

// clang-format off
constexpr FapInfo kFaps[kFapCount] = {
    {1, "viseme", "High-level: blend of two visemes (fields viseme_select1, viseme_select2, viseme_blend, viseme_def)", FapuKind::none, Direction::none, Motion::none, {0, 0}, {0, 0}, false, 0, 1, 1, 0, 0},
    {2, "expression", "High-level: blend of two of the 6 primary expressions (expression_select1, expression_intensity1, expression_select2, expression_intensity2, init_face, expression_def)", FapuKind::none, Direction::none, Motion::none, {0, 0}, {0, 0}, false, 0, 1, 1, 0, 0},
    {3, "open_jaw", "Vertical jaw drop (does not itself open the lips)", FapuKind::mns, Direction::unidirectional, Motion::down, {2, 1}, {0, 0}, false, 2, 4, 2, 1080, 360},
    {4, "lower_t_midlip", "Vertical move of middle of inner upper lip", FapuKind::mns, Direction::bidirectional, Motion::down, {2, 2}, {0, 0}, false, 2, 2, 2, 600, 180},
    {5, "raise_b_midlip", "Vertical move of middle of inner lower lip", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 3}, {0, 0}, false, 2, 2, 2, 1860, 600},
    {6, "stretch_l_cornerlip", "Horizontal move of left inner lip corner", FapuKind::mw, Direction::bidirectional, Motion::left, {2, 4}, {0, 0}, false, 2, 2, 2, 600, 180},
    {7, "stretch_r_cornerlip", "Horizontal move of right inner lip corner", FapuKind::mw, Direction::bidirectional, Motion::right, {2, 5}, {0, 0}, false, 2, 2, 2, 600, 180},
    {8, "lower_t_lip_lm", "Vertical move of inner upper lip point halfway between middle and left corner", FapuKind::mns, Direction::bidirectional, Motion::down, {2, 6}, {0, 0}, false, 2, 2, 2, 600, 180},
    {9, "lower_t_lip_rm", "Vertical move of inner upper lip point halfway between middle and right corner", FapuKind::mns, Direction::bidirectional, Motion::down, {2, 7}, {0, 0}, false, 2, 2, 2, 600, 180},
    {10, "raise_b_lip_lm", "Vertical move of inner lower lip point halfway between middle and left corner", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 8}, {0, 0}, false, 2, 2, 2, 1860, 600},
    {11, "raise_b_lip_rm", "Vertical move of inner lower lip point halfway between middle and right corner", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 9}, {0, 0}, false, 2, 2, 2, 1860, 600},
    {12, "raise_l_cornerlip", "Vertical move of left inner lip corner", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 4}, {0, 0}, false, 2, 2, 2, 600, 180},
    {13, "raise_r_cornerlip", "Vertical move of right inner lip corner", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 5}, {0, 0}, false, 2, 2, 2, 600, 180},
    {14, "thrust_jaw", "Jaw moves forward (depth)", FapuKind::mns, Direction::unidirectional, Motion::forward, {2, 1}, {0, 0}, false, 2, 1, 2, 600, 180},
    {15, "shift_jaw", "Jaw moves sideways", FapuKind::mw, Direction::bidirectional, Motion::right, {2, 1}, {0, 0}, false, 2, 1, 2, 1080, 360},
    {16, "push_b_lip", "Depth move of middle of lower lip", FapuKind::mns, Direction::bidirectional, Motion::forward, {2, 3}, {0, 0}, false, 2, 1, 2, 1080, 360},
    {17, "push_t_lip", "Depth move of middle of upper lip", FapuKind::mns, Direction::bidirectional, Motion::forward, {2, 2}, {0, 0}, false, 2, 1, 2, 1080, 360},
    {18, "depress_chin", "Chin pushed up and compressed (as in sadness)", FapuKind::mns, Direction::bidirectional, Motion::up, {2, 10}, {0, 0}, false, 2, 1, 2, 420, 180},
    {19, "close_t_l_eyelid", "Vertical move of left upper eyelid", FapuKind::irisd, Direction::bidirectional, Motion::down, {3, 1}, {0, 0}, false, 3, 1, 3, 1080, 600},
    {20, "close_t_r_eyelid", "Vertical move of right upper eyelid", FapuKind::irisd, Direction::bidirectional, Motion::down, {3, 2}, {0, 0}, false, 3, 1, 3, 1080, 600},
    {21, "close_b_l_eyelid", "Vertical move of left lower eyelid", FapuKind::irisd, Direction::bidirectional, Motion::up, {3, 3}, {0, 0}, false, 3, 1, 3, 600, 240},
    {22, "close_b_r_eyelid", "Vertical move of right lower eyelid", FapuKind::irisd, Direction::bidirectional, Motion::up, {3, 4}, {0, 0}, false, 3, 1, 3, 600, 240},
    {23, "yaw_l_eyeball", "Horizontal rotation of left eyeball", FapuKind::au, Direction::bidirectional, Motion::left, {3, 5}, {0, 0}, true, 3, 128, 3, 1200, 420},
    {24, "yaw_r_eyeball", "Horizontal rotation of right eyeball", FapuKind::au, Direction::bidirectional, Motion::left, {3, 6}, {0, 0}, true, 3, 128, 3, 1200, 420},
    {25, "pitch_l_eyeball", "Vertical rotation of left eyeball", FapuKind::au, Direction::bidirectional, Motion::down, {3, 5}, {0, 0}, true, 3, 128, 3, 900, 300},
    {26, "pitch_r_eyeball", "Vertical rotation of right eyeball", FapuKind::au, Direction::bidirectional, Motion::down, {3, 6}, {0, 0}, true, 3, 128, 3, 900, 300},
    {27, "thrust_l_eyeball", "Depth move of left eyeball", FapuKind::es, Direction::bidirectional, Motion::forward, {3, 5}, {0, 0}, false, 3, 1, 3, 600, 180},
    {28, "thrust_r_eyeball", "Depth move of right eyeball", FapuKind::es, Direction::bidirectional, Motion::forward, {3, 6}, {0, 0}, false, 3, 1, 3, 600, 180},
    {29, "dilate_l_pupil", "Left pupil dilation (iris/pupil size change)", FapuKind::irisd, Direction::bidirectional, Motion::growing, {3, 5}, {0, 0}, false, 3, 1, 3, 420, 120},
    {30, "dilate_r_pupil", "Right pupil dilation", FapuKind::irisd, Direction::bidirectional, Motion::growing, {3, 6}, {0, 0}, false, 3, 1, 3, 420, 120},
    {31, "raise_l_i_eyebrow", "Vertical move of inner end of left eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 1}, {0, 0}, false, 4, 2, 4, 900, 360},
    {32, "raise_r_i_eyebrow", "Vertical move of inner end of right eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 2}, {0, 0}, false, 4, 2, 4, 900, 360},
    {33, "raise_l_m_eyebrow", "Vertical move of middle of left eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 3}, {0, 0}, false, 4, 2, 4, 900, 360},
    {34, "raise_r_m_eyebrow", "Vertical move of middle of right eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 4}, {0, 0}, false, 4, 2, 4, 900, 360},
    {35, "raise_l_o_eyebrow", "Vertical move of outer end of left eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 5}, {0, 0}, false, 4, 2, 4, 900, 360},
    {36, "raise_r_o_eyebrow", "Vertical move of outer end of right eyebrow", FapuKind::ens, Direction::bidirectional, Motion::up, {4, 6}, {0, 0}, false, 4, 2, 4, 900, 360},
    {37, "squeeze_l_eyebrow", "Horizontal move of left eyebrow (toward face centre when positive)", FapuKind::es, Direction::bidirectional, Motion::right, {4, 1}, {0, 0}, false, 4, 1, 4, 900, 300},
    {38, "squeeze_r_eyebrow", "Horizontal move of right eyebrow (toward face centre when positive)", FapuKind::es, Direction::bidirectional, Motion::left, {4, 2}, {0, 0}, false, 4, 1, 4, 900, 300},
    {39, "puff_l_cheek", "Horizontal bulge of left cheek", FapuKind::es, Direction::bidirectional, Motion::left, {5, 1}, {0, 0}, false, 5, 2, 5, 900, 300},
    {40, "puff_r_cheek", "Horizontal bulge of right cheek", FapuKind::es, Direction::bidirectional, Motion::right, {5, 2}, {0, 0}, false, 5, 2, 5, 900, 300},
    {41, "lift_l_cheek", "Vertical lift of left cheek", FapuKind::ens, Direction::unidirectional, Motion::up, {5, 3}, {0, 0}, false, 5, 2, 5, 600, 180},
    {42, "lift_r_cheek", "Vertical lift of right cheek", FapuKind::ens, Direction::unidirectional, Motion::up, {5, 4}, {0, 0}, false, 5, 2, 5, 600, 180},
    {43, "shift_tongue_tip", "Sideways move of tongue tip", FapuKind::mw, Direction::bidirectional, Motion::right, {6, 1}, {0, 0}, false, 6, 1, 6, 1080, 420},
    {44, "raise_tongue_tip", "Vertical move of tongue tip", FapuKind::mns, Direction::bidirectional, Motion::up, {6, 1}, {0, 0}, false, 6, 1, 6, 1080, 420},
    {45, "thrust_tongue_tip", "Depth move of tongue tip", FapuKind::mw, Direction::bidirectional, Motion::forward, {6, 1}, {0, 0}, false, 6, 1, 6, 1080, 420},
    {46, "raise_tongue", "Vertical move of tongue body", FapuKind::mns, Direction::bidirectional, Motion::up, {6, 2}, {0, 0}, false, 6, 1, 6, 1080, 420},
    {47, "tongue_roll", "Rolling of tongue sides into a U shape", FapuKind::au, Direction::unidirectional, Motion::concave_upward, {6, 3}, {6, 4}, false, 6, 512, 6, 1080, 420},
    {48, "head_pitch", "Head pitch about top of spine", FapuKind::au, Direction::bidirectional, Motion::down, {7, 1}, {0, 0}, true, 7, 170, 7, 1860, 600},
    {49, "head_yaw", "Head yaw about top of spine", FapuKind::au, Direction::bidirectional, Motion::left, {7, 1}, {0, 0}, true, 7, 170, 7, 1860, 600},
    {50, "head_roll", "Head roll about top of spine", FapuKind::au, Direction::bidirectional, Motion::right, {7, 1}, {0, 0}, true, 7, 170, 7, 1860, 600},
    {51, "lower_t_midlip_o", "Vertical move of middle of outer upper lip", FapuKind::mns, Direction::bidirectional, Motion::down, {8, 1}, {0, 0}, false, 8, 2, 8, 600, 180},
    {52, "raise_b_midlip_o", "Vertical move of middle of outer lower lip", FapuKind::mns, Direction::bidirectional, Motion::up, {8, 2}, {0, 0}, false, 8, 2, 8, 1860, 600},
    {53, "stretch_l_cornerlip_o", "Horizontal move of left outer lip corner", FapuKind::mw, Direction::bidirectional, Motion::left, {8, 3}, {0, 0}, false, 8, 2, 8, 600, 180},
    {54, "stretch_r_cornerlip_o", "Horizontal move of right outer lip corner", FapuKind::mw, Direction::bidirectional, Motion::right, {8, 4}, {0, 0}, false, 8, 2, 8, 600, 180},
    {55, "lower_t_lip_lm_o", "Vertical move of outer upper lip point halfway between middle and left corner", FapuKind::mns, Direction::bidirectional, Motion::down, {8, 5}, {0, 0}, false, 8, 2, 8, 600, 180},
    {56, "lower_t_lip_rm_o", "Vertical move of outer upper lip point halfway between middle and right corner", FapuKind::mns, Direction::bidirectional, Motion::down, {8, 6}, {0, 0}, false, 8, 2, 8, 600, 180},
    {57, "raise_b_lip_lm_o", "Vertical move of outer lower lip point halfway between middle and left corner", FapuKind::mns, Direction::bidirectional, Motion::up, {8, 7}, {0, 0}, false, 8, 2, 8, 1860, 600},
    {58, "raise_b_lip_rm_o", "Vertical move of outer lower lip point halfway between middle and right corner", FapuKind::mns, Direction::bidirectional, Motion::up, {8, 8}, {0, 0}, false, 8, 2, 8, 1860, 600},
    {59, "raise_l_cornerlip_o", "Vertical move of left outer lip corner", FapuKind::mns, Direction::bidirectional, Motion::up, {8, 3}, {0, 0}, false, 8, 2, 8, 600, 180},
    {60, "raise_r_cornerlip_o", "Vertical move of right outer lip corner", FapuKind::mns, Direction::bidirectional, Motion::up, {8, 4}, {0, 0}, false, 8, 2, 8, 600, 180},
    {61, "stretch_l_nose", "Horizontal move of left side of nose (nostril)", FapuKind::ens, Direction::bidirectional, Motion::left, {9, 1}, {0, 0}, false, 9, 1, 9, 540, 120},
    {62, "stretch_r_nose", "Horizontal move of right side of nose (nostril)", FapuKind::ens, Direction::bidirectional, Motion::right, {9, 2}, {0, 0}, false, 9, 1, 9, 540, 120},
    {63, "raise_nose", "Vertical move of nose tip", FapuKind::ens, Direction::bidirectional, Motion::up, {9, 3}, {0, 0}, false, 9, 1, 9, 680, 180},
    {64, "bend_nose", "Horizontal move of nose tip", FapuKind::ens, Direction::bidirectional, Motion::right, {9, 3}, {0, 0}, false, 9, 1, 9, 900, 180},
    {65, "raise_l_ear", "Vertical move of left ear", FapuKind::ens, Direction::bidirectional, Motion::up, {10, 1}, {0, 0}, false, 10, 1, 10, 900, 240},
    {66, "raise_r_ear", "Vertical move of right ear", FapuKind::ens, Direction::bidirectional, Motion::up, {10, 2}, {0, 0}, false, 10, 1, 10, 900, 240},
    {67, "pull_l_ear", "Horizontal move of left ear (away from head)", FapuKind::ens, Direction::bidirectional, Motion::left, {10, 3}, {0, 0}, false, 10, 1, 10, 900, 300},
    {68, "pull_r_ear", "Horizontal move of right ear (away from head)", FapuKind::ens, Direction::bidirectional, Motion::right, {10, 4}, {0, 0}, false, 10, 1, 10, 900, 300},
};
// clang-format on

}  // namespace

std::span<const FapInfo, kFapCount> fap_table() { return std::span<const FapInfo, kFapCount>(kFaps); }

const FapInfo& fap_info(int number) {
  assert(number >= 1 && number <= kFapCount);
  return kFaps[number - 1];
}

std::optional<int> fap_by_name(std::string_view name) {
  for (const FapInfo& f : kFaps)
    if (name == f.name) return f.number;
  return std::nullopt;
}

int FapInfo::axis() const {
  if (is_rotation()) {
    switch (positive_motion) {
      case Motion::down: return 0;   // pitch
      case Motion::left: return 1;   // yaw
      case Motion::right: return 2;  // roll
      default: return -1;            // tongue roll is not an axis rotation
    }
  }
  switch (positive_motion) {
    case Motion::left:
    case Motion::right: return 0;
    case Motion::up:
    case Motion::down: return 1;
    case Motion::forward: return 2;
    default: return -1;
  }
}

int FapInfo::sign() const {
  if (is_rotation()) return axis() >= 0 ? 1 : 0;
  switch (positive_motion) {
    case Motion::left:
    case Motion::up:
    case Motion::forward: return 1;
    case Motion::right:
    case Motion::down: return -1;
    default: return 0;
  }
}

FapRange fap_mask_group(int group) {
  static constexpr int kStart[11] = {1, 3, 19, 31, 39, 43, 48, 51, 61, 65, 69};
  assert(group >= 1 && group <= 10);
  return {kStart[group - 1], kStart[group]};
}

const char* to_string(FapuKind unit) {
  switch (unit) {
    case FapuKind::irisd: return "IRISD";
    case FapuKind::es: return "ES";
    case FapuKind::ens: return "ENS";
    case FapuKind::mns: return "MNS";
    case FapuKind::mw: return "MW";
    case FapuKind::au: return "AU";
    case FapuKind::none: break;
  }
  return "na";
}

const char* to_string(Motion motion) {
  switch (motion) {
    case Motion::up: return "up";
    case Motion::down: return "down";
    case Motion::left: return "left";
    case Motion::right: return "right";
    case Motion::forward: return "forward";
    case Motion::growing: return "growing";
    case Motion::concave_upward: return "concave upward";
    case Motion::none: break;
  }
  return "na";
}

FapMirror fap_mirror(int number) {
  // Left FAP, right FAP, sign.
  static constexpr int kPairs[][3] = {
      {6, 7, 1},   {8, 9, 1},   {10, 11, 1}, {12, 13, 1}, {19, 20, 1}, {21, 22, 1}, {23, 24, -1}, {25, 26, 1},
      {27, 28, 1}, {29, 30, 1}, {31, 32, 1}, {33, 34, 1}, {35, 36, 1}, {37, 38, 1}, {39, 40, 1},  {41, 42, 1},
      {53, 54, 1}, {55, 56, 1}, {57, 58, 1}, {59, 60, 1}, {61, 62, 1}, {65, 66, 1}, {67, 68, 1}};
  for (const auto& p : kPairs) {
    if (p[0] == number) return {p[1], p[2]};
    if (p[1] == number) return {p[0], p[2]};
  }
  return {};
}

}  // namespace fae
