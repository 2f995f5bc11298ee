#pragma once
// Rule generation: once per neutral model, each FAP's weighting plugin weighs its domain, the weight
// families share, the reach carries the weights over the FAP's working range (fae/rules/reach.hpp),
// its movement plugin turns the weighted domain into the FAP's Rule (fae/rules/rule.hpp), and the
// rule holds where its fold certificate ends (fae/rules/fold_certificate.hpp; docs/movements.md).
#include <array>
#include <map>
#include <string>
#include <vector>

#include "fae/core/diagnostics.hpp"
#include "fae/core/registry.hpp"
#include "fae/model/face_model.hpp"
#include "fae/rules/fold_certificate.hpp"
#include "fae/rules/joint_limit.hpp"
#include "fae/rules/lid_contact.hpp"
#include "fae/rules/lip_contact.hpp"
#include "fae/rules/reach.hpp"
#include "fae/rules/rule.hpp"

namespace fae {

struct RuleOptions {
  // Weighting plugin for every FAP (overrides the model's choice); empty: the model's, else
  // kDefaultWeighting.
  std::string weighting;
  std::map<int, std::string> movement;  // per-FAP movement override
  // Weights raised until no face folds at the working range's ends (fae/rules/reach.hpp); off, each
  // weighting's weights as they are.
  bool reach = true;
  double reach_margin = 0.2;  // the fraction of its area a face keeps there (the certificate's margin)
  double reach_strain = 0;    // and the most an edge stretches there, a fraction of its length (0: any;
                              // off by default: docs/weighting.md, "Reach")
  bool lip_contact = true;    // the lips meet but do not cross (fae/rules/lip_contact.hpp)
  bool lid_contact = true;    // an eye's lids meet but do not cross (fae/rules/lid_contact.hpp)
};

inline constexpr const char* kDefaultWeighting = "fae_bounds";

struct RuleSet {
  std::vector<Rule> rules;                 // in stage order (rigid parts, local, head), by FAP within
  std::array<int, kFapCount + 1> count{};  // rules per FAP
  Fapu fapu;
  std::size_t vertex_count = 0;
  LipContact lip_contact;  // applied after the local stage; empty when off
  LidContact lid_contact;  // applied to the values before the rules; empty when off
  JointLimits joints;      // likewise, before the lid contact (fae/rules/joint_limit.hpp)
  // Per FAP: the certificate of its rule as the movement made it, searched over twice its working
  // range (fae/core/working_range.hpp), where the rule holds (with its mirror's), and what reach() did.
  std::array<CertifiedRange, kFapCount + 1> certified{};
  std::array<ReachReport, kFapCount + 1> reach{};
};

// Generates the rules of every FAP the model defines. FAPs that cannot be generated (a missing
// plugin, a movement's error) are errors naming the FAP.
Expected<RuleSet> generate_rules(const FaceModel& model, const Registry& registry, const RuleOptions& options,
                                 Diagnostics& diagnostics);

// Where a movement turns: the eyeball's centre for eye movements, 7.1 for the head, the jaw
// pivot for FAP 3 (its params pivot_x/y/z, else between the ear lobes 10.7 and 10.8, else
// the lower teeth's pivot), the tongue's axis for its roll; else the feature point.
Eigen::Vector3d movement_pivot(const FaceModel& model, int fap, const std::string& movement);

// FAPs 27/28 (thrust_l/r_eyeball) and the lid FAPs whose domains such a thrust carries
// (19, 21 for the left eye; 20, 22 for the right).
inline bool is_eyeball_thrust(int fap) { return fap == 27 || fap == 28; }
inline std::array<int, 2> eyeball_thrust_lids(int fap) {
  return fap == 27 ? std::array<int, 2>{19, 21} : std::array<int, 2>{20, 22};
}

// Weights of the head rotations: 1 from the bottom of the chin (2.1) up, falling to 0 at the
// lowest vertex of the domain (the neck's cut): linear in height, its two ends rounded over
// kNeckRounding of the fall-off's length each (continuous slope, steepest 1/(1 - kNeckRounding)
// times the mean).
inline constexpr double kNeckRounding = 0.1;
std::vector<float> neck_falloff(const FaceModel& model, const std::vector<int>& domain);

}  // namespace fae
