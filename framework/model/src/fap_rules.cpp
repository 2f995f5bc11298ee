// FAE's default rule per FAP: movement, domain, bounding points (fae/model/semantics.hpp).
#include <array>

#include "fae/model/semantics.hpp"

namespace fae {
namespace {

using FP = FeaturePointId;
constexpr FP none{};
constexpr FapuKind IRISD = FapuKind::irisd, MNS = FapuKind::mns, MW = FapuKind::mw, ES = FapuKind::es,
                   ENS = FapuKind::ens;

// Planes: the lip line (through the mouth corners, containing z), the eye lines, the brow
// line, the midline, the jaw line (level with the ear lobes).
constexpr PlaneRule above_lips{{2, 4}, {2, 5}, 'z', {8, 1}};
constexpr PlaneRule below_lips{{2, 4}, {2, 5}, 'z', {8, 2}};
constexpr PlaneRule above_eye_l{{3, 7}, {3, 11}, 'z', {3, 13}};
constexpr PlaneRule below_eye_l{{3, 7}, {3, 11}, 'z', {3, 9}};
constexpr PlaneRule above_eye_r{{3, 8}, {3, 12}, 'z', {3, 14}};
constexpr PlaneRule below_eye_r{{3, 8}, {3, 12}, 'z', {3, 10}};
constexpr PlaneRule below_brow_l{{4, 1}, {4, 5}, 'z', {3, 1}};
constexpr PlaneRule below_brow_r{{4, 2}, {4, 6}, 'z', {3, 2}};
constexpr PlaneRule above_lid_l{{3, 13}, {3, 14}, 'z', {4, 3}};
constexpr PlaneRule above_lid_r{{3, 13}, {3, 14}, 'z', {4, 4}};
constexpr PlaneRule left_half{{9, 3}, {11, 1}, 'z', {3, 7}};        // kept: the left eye's outer corner
constexpr PlaneRule right_half{{9, 3}, {11, 1}, 'z', {3, 12}};      // (not the pupils: a head may have none)
constexpr PlaneRule below_jaw_line{{10, 7}, {10, 8}, 'z', {2, 1}};  // below the ear lobes

// clang-format off
constexpr FapRule kRules[] = {
  // jaw
  {3,  "jaw",           DomainKind::disc, {2, 1}, {2, 13}, FapuKind::none, 1.15, {below_lips, below_jaw_line}, {FP{2, 13}, FP{2, 14}, FP{2, 4}, FP{2, 5}}, {"teeth_lower", "tongue"}},
  // inner lip
  {4,  "translate_axis", DomainKind::disc, {2, 2}, none, MNS, 1.25, {above_lips}, {FP{2, 4}, FP{2, 5}, FP{9, 15}}, {}},
  {5,  "translate_axis", DomainKind::disc, {2, 3}, none, MNS, 1.4,  {below_lips}, {FP{2, 4}, FP{2, 5}, FP{2, 10}}, {}},
  {6,  "translate_axis", DomainKind::disc, {2, 4}, none, MW,  0.55, {}, {FP{2, 2}, FP{2, 3}, FP{5, 1}}, {}},
  {7,  "translate_axis", DomainKind::disc, {2, 5}, none, MW,  0.55, {}, {FP{2, 2}, FP{2, 3}, FP{5, 2}}, {}},
  {8,  "translate_axis", DomainKind::disc, {2, 6}, none, MNS, 1.0,  {above_lips}, {FP{2, 2}, FP{2, 4}, FP{9, 15}}, {}},
  {9,  "translate_axis", DomainKind::disc, {2, 7}, none, MNS, 1.0,  {above_lips}, {FP{2, 2}, FP{2, 5}, FP{9, 15}}, {}},
  {10, "translate_axis", DomainKind::disc, {2, 8}, none, MNS, 1.1,  {below_lips}, {FP{2, 3}, FP{2, 4}, FP{2, 10}}, {}},
  {11, "translate_axis", DomainKind::disc, {2, 9}, none, MNS, 1.1,  {below_lips}, {FP{2, 3}, FP{2, 5}, FP{2, 10}}, {}},
  {12, "translate_axis", DomainKind::disc, {2, 4}, none, MW,  0.55, {}, {FP{2, 2}, FP{2, 3}, FP{5, 1}}, {}},
  {13, "translate_axis", DomainKind::disc, {2, 5}, none, MW,  0.55, {}, {FP{2, 2}, FP{2, 3}, FP{5, 2}}, {}},
  {14, "translate_axis", DomainKind::disc, {2, 1}, {2, 13}, FapuKind::none, 1.15, {below_lips, below_jaw_line}, {FP{2, 13}, FP{2, 14}, FP{2, 4}, FP{2, 5}}, {"teeth_lower", "tongue"}},
  {15, "translate_axis", DomainKind::disc, {2, 1}, {2, 13}, FapuKind::none, 1.15, {below_lips, below_jaw_line}, {FP{2, 13}, FP{2, 14}, FP{2, 4}, FP{2, 5}}, {"teeth_lower", "tongue"}},
  {16, "translate_axis", DomainKind::disc, {2, 3}, none, MNS, 1.4,  {below_lips}, {FP{2, 4}, FP{2, 5}, FP{2, 10}}, {}},
  {17, "translate_axis", DomainKind::disc, {2, 2}, none, MNS, 1.25, {above_lips}, {FP{2, 4}, FP{2, 5}, FP{9, 15}}, {}},
  {18, "translate_axis", DomainKind::disc, {2, 10}, none, MNS, 1.3, {below_lips}, {FP{2, 11}, FP{2, 12}, FP{2, 1}, FP{8, 2}}, {}},
  // eyelids
  {19, "rotate_weighted_x", DomainKind::disc, {3, 7}, {3, 11}, FapuKind::none, 0.62, {above_eye_l, below_brow_l}, {FP{3, 7}, FP{3, 11}, FP{3, 13}}, {}},
  {20, "rotate_weighted_x", DomainKind::disc, {3, 8}, {3, 12}, FapuKind::none, 0.62, {above_eye_r, below_brow_r}, {FP{3, 8}, FP{3, 12}, FP{3, 14}}, {}},
  {21, "rotate_weighted_x", DomainKind::disc, {3, 7}, {3, 11}, FapuKind::none, 0.6, {below_eye_l}, {FP{3, 7}, FP{3, 11}, FP{3, 9}}, {}},
  {22, "rotate_weighted_x", DomainKind::disc, {3, 8}, {3, 12}, FapuKind::none, 0.6, {below_eye_r}, {FP{3, 8}, FP{3, 12}, FP{3, 10}}, {}},
  // eyeballs and pupils
  {23, "rotate_rigid",   DomainKind::piece, {3, 5}, none, FapuKind::none, 0, {}, {}, {}},
  {24, "rotate_rigid",   DomainKind::piece, {3, 6}, none, FapuKind::none, 0, {}, {}, {}},
  {25, "rotate_rigid",   DomainKind::piece, {3, 5}, none, FapuKind::none, 0, {}, {}, {}},
  {26, "rotate_rigid",   DomainKind::piece, {3, 6}, none, FapuKind::none, 0, {}, {}, {}},
  {27, "translate_axis", DomainKind::piece, {3, 5}, none, FapuKind::none, 0, {}, {}, {}},
  {28, "translate_axis", DomainKind::piece, {3, 6}, none, FapuKind::none, 0, {}, {}, {}},
  {29, "dilate_pupil",   DomainKind::disc, {3, 5}, none, IRISD, 0.56, {}, {}, {}},
  {30, "dilate_pupil",   DomainKind::disc, {3, 6}, none, IRISD, 0.56, {}, {}, {}},
  // eyebrows
  {31, "translate_surface", DomainKind::disc, {4, 1}, {4, 3}, FapuKind::none, 1.45, {above_lid_l, left_half}, {FP{4, 3}, FP{3, 13}}, {}},
  {32, "translate_surface", DomainKind::disc, {4, 2}, {4, 4}, FapuKind::none, 1.45, {above_lid_r, right_half}, {FP{4, 4}, FP{3, 14}}, {}},
  {33, "translate_surface", DomainKind::disc, {4, 3}, {4, 1}, FapuKind::none, 1.35, {above_lid_l, left_half}, {FP{4, 1}, FP{4, 5}, FP{3, 13}}, {}},
  {34, "translate_surface", DomainKind::disc, {4, 4}, {4, 2}, FapuKind::none, 1.35, {above_lid_r, right_half}, {FP{4, 2}, FP{4, 6}, FP{3, 14}}, {}},
  {35, "translate_surface", DomainKind::disc, {4, 5}, {4, 3}, FapuKind::none, 1.3, {above_lid_l, left_half}, {FP{4, 3}, FP{3, 7}}, {}},
  {36, "translate_surface", DomainKind::disc, {4, 6}, {4, 4}, FapuKind::none, 1.3, {above_lid_r, right_half}, {FP{4, 4}, FP{3, 12}}, {}},
  {37, "translate_surface", DomainKind::disc, {4, 1}, {4, 3}, FapuKind::none, 1.45, {above_lid_l, left_half}, {FP{4, 3}, FP{3, 13}}, {}},
  {38, "translate_surface", DomainKind::disc, {4, 2}, {4, 4}, FapuKind::none, 1.45, {above_lid_r, right_half}, {FP{4, 4}, FP{3, 14}}, {}},
  // cheeks
  {39, "translate_axis"   , DomainKind::disc, {5, 1}, none, ES, 0.36, {left_half}, {FP{8, 3}, FP{5, 3}}, {}},
  {40, "translate_axis"   , DomainKind::disc, {5, 2}, none, ES, 0.36, {right_half}, {FP{8, 4}, FP{5, 4}}, {}},
  {41, "translate_surface", DomainKind::disc, {5, 3}, none, ENS, 0.5, {left_half}, {FP{3, 9}, FP{5, 1}}, {}},
  {42, "translate_surface", DomainKind::disc, {5, 4}, none, ENS, 0.5, {right_half}, {FP{3, 10}, FP{5, 2}}, {}},
  // tongue
  {43, "translate_axis", DomainKind::piece, {6, 1}, none, FapuKind::none, 0, {}, {FP{6, 2}}, {}},
  {44, "translate_axis", DomainKind::piece, {6, 1}, none, FapuKind::none, 0, {}, {FP{6, 2}}, {}},
  {45, "translate_axis", DomainKind::piece, {6, 1}, none, FapuKind::none, 0, {}, {FP{6, 2}}, {}},
  {46, "translate_axis", DomainKind::piece, {6, 2}, none, FapuKind::none, 0, {}, {FP{6, 1}}, {}},
  {47, "tongue_roll",    DomainKind::piece, {6, 1}, none, FapuKind::none, 0, {}, {FP{6, 3}, FP{6, 4}}, {}},
  // head
  {48, "rotate_rigid", DomainKind::everything, {7, 1}, none, FapuKind::none, 0, {}, {FP{2, 1}, FP{7, 1}}, {}},
  {49, "rotate_rigid", DomainKind::everything, {7, 1}, none, FapuKind::none, 0, {}, {FP{2, 1}, FP{7, 1}}, {}},
  {50, "rotate_rigid", DomainKind::everything, {7, 1}, none, FapuKind::none, 0, {}, {FP{2, 1}, FP{7, 1}}, {}},
  // outer lip
  {51, "translate_axis", DomainKind::disc, {8, 1}, none, MNS, 1.2, {above_lips}, {FP{8, 3}, FP{8, 4}, FP{9, 15}}, {}},
  {52, "translate_axis", DomainKind::disc, {8, 2}, none, MNS, 1.4, {below_lips}, {FP{8, 3}, FP{8, 4}, FP{2, 10}}, {}},
  {53, "translate_axis", DomainKind::disc, {8, 3}, none, MW,  0.6, {}, {FP{8, 1}, FP{8, 2}, FP{5, 1}}, {}},
  {54, "translate_axis", DomainKind::disc, {8, 4}, none, MW,  0.6, {}, {FP{8, 1}, FP{8, 2}, FP{5, 2}}, {}},
  {55, "translate_axis", DomainKind::disc, {8, 5}, none, MNS, 1.0, {above_lips}, {FP{8, 1}, FP{8, 3}, FP{9, 15}}, {}},
  {56, "translate_axis", DomainKind::disc, {8, 6}, none, MNS, 1.0, {above_lips}, {FP{8, 1}, FP{8, 4}, FP{9, 15}}, {}},
  {57, "translate_axis", DomainKind::disc, {8, 7}, none, MNS, 1.1, {below_lips}, {FP{8, 2}, FP{8, 3}, FP{2, 10}}, {}},
  {58, "translate_axis", DomainKind::disc, {8, 8}, none, MNS, 1.1, {below_lips}, {FP{8, 2}, FP{8, 4}, FP{2, 10}}, {}},
  {59, "translate_axis", DomainKind::disc, {8, 3}, none, MW,  0.6, {}, {FP{8, 1}, FP{8, 2}, FP{5, 1}}, {}},
  {60, "translate_axis", DomainKind::disc, {8, 4}, none, MW,  0.6, {}, {FP{8, 1}, FP{8, 2}, FP{5, 2}}, {}},
  // nose
  {61, "translate_axis"   , DomainKind::disc, {9, 1}, none, ENS, 0.3, {left_half}, {FP{9, 3}, FP{5, 3}}, {}},
  {62, "translate_axis"   , DomainKind::disc, {9, 2}, none, ENS, 0.3, {right_half}, {FP{9, 3}, FP{5, 4}}, {}},
  {63, "translate_axis",    DomainKind::disc, {9, 3}, none, ENS, 0.42, {}, {FP{9, 12}, FP{9, 15}}, {}},
  {64, "translate_axis",    DomainKind::disc, {9, 3}, none, ENS, 0.42, {}, {FP{9, 12}, FP{9, 15}}, {}},
  // ears
  {65, "translate_axis", DomainKind::piece, {10, 1}, none, FapuKind::none, 0, {}, {FP{10, 9}, FP{10, 7}}, {}},
  {66, "translate_axis", DomainKind::piece, {10, 2}, none, FapuKind::none, 0, {}, {FP{10, 10}, FP{10, 8}}, {}},
  {67, "translate_axis", DomainKind::piece, {10, 3}, none, FapuKind::none, 0, {}, {FP{10, 9}, FP{10, 7}}, {}},
  {68, "translate_axis", DomainKind::piece, {10, 4}, none, FapuKind::none, 0, {}, {FP{10, 10}, FP{10, 8}}, {}},
};
// clang-format on

static_assert(std::size(kRules) == kFapCount - 2);

}  // namespace

std::span<const FapRule> fap_rules() { return kRules; }

const FapRule* fap_rule(int fap) {
  if (fap < kFirstLowLevelFap || fap > kFapCount) return nullptr;
  return &kRules[fap - kFirstLowLevelFap];
}

}  // namespace fae
