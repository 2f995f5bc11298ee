#pragma once
// The rig (docs/rig.md): a model's rules as glTF 2.0 controls any engine can drive. The local
// movements become morph targets: a rule's value axis is cut into intervals as its borders cut it
// (rotations of the local stage, such as the eyelids', and paths that bend, such as the brows'
// over the surface, are first sampled and then merged into as few chords as keep every vertex
// within `tolerance` of the rule's own path), one target per interval with a delta per FAP unit,
// so that a target's weight is the part of the FAP value that lies within its interval. The rigid
// and head rotations become a skeleton: the head (48-50) with its neck fall-off as skin weights,
// and under it one joint per group of rigid-part turns (the jaw of FAP 3 with the teeth and
// tongue it carries, each eyeball's yaw and pitch). Joint limits and lid contact, which adjust the
// values before the rules, are applied to the values the rig is posed with.
//
// What glTF evaluates differs from the animator in three ways, measured in docs/rig.md: a skin
// weight w between 0 and 1 blends w R + (1 - w) I where the animator turns by w times the angle
// (the neck); glTF turns a vertex's morphed position with its joint, where the animator adds a
// local displacement after the jaw has turned (the lower lip with the jaw open); and lip contact,
// and eyeball contact, corrections per frame that no FAP's own target can hold, are in a stream
// written on the rig (contact_targets below) but not in the rig an engine drives from FAP values.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "fae/core/diagnostics.hpp"
#include "fae/core/error.hpp"
#include "fae/core/fap_table.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/render/image.hpp"
#include "fae/rules/rule_generation.hpp"

namespace fae {

// One morph target: FAP `fap` over the interval [from, to] of its value axis (FAP units, one
// side of 0). Its weight for value F is the signed part of [0, F] inside the interval; a rule's
// outer intervals extend without bound (open_below: from is -infinity, open_above: to is
// +infinity), as the rule's own do.
struct RigTarget {
  int fap = 0;
  std::string name;  // fap31_raise_l_i_eyebrow, then _2, _3, ... for its further intervals
  float from = 0, to = 0;
  bool open_below = false, open_above = false;
  std::vector<std::uint32_t> vertices;  // mesh vertices, increasing
  std::vector<float> delta;             // 3 floats per vertex: model units per FAP unit
};
double rig_target_weight(const RigTarget& target, double value);

// A joint of the skeleton. Its rotation is the product of its turns, the first applied first
// (R = R_last ... R_first); each turn's angle is piecewise linear in its FAP's value between
// `borders` (angles there in radians; beyond the outer borders the outer slopes go on).
struct RigJoint {
  std::string name;                // "root", "head", "jaw", "eye_l", "eye_r", ...
  int parent = -1;                 // index in Rig::joints, before this one; -1 for the root
  Eigen::Vector3f pivot{0, 0, 0};  // model space, at neutral
  struct Turn {
    int fap = 0;
    Eigen::Vector3f axis{1, 0, 0};  // unit
    std::vector<float> borders, angles;
  };
  std::vector<Turn> turns;
  Eigen::Quaternionf rotation(const FapValues& values) const;
};

struct Rig {
  std::vector<RigTarget> targets;
  std::vector<RigJoint> joints;  // joints[0] is the root, which never turns
  // Skin: per mesh vertex four (joint, weight) with the weights summing to 1, unused slots joint 0
  // with weight 0.
  std::vector<std::array<std::uint16_t, 4>> skin_joints;
  std::vector<std::array<float, 4>> skin_weights;
  JointLimits joint_limits;  // applied to the values first, as the animator does
  LidContact lid_contact;
  Fapu fapu;
  float tolerance = 0;             // model units: a chord's largest distance from its rule's path
  std::vector<std::string> notes;  // what the rig approximates, for reports

  // The values as the animator adjusts them (joint limits, then lid contact).
  FapValues adjusted(const FapValues& sent) const;
  // Morph weights (targets.size()) and joint rotations (joints.size(), local to each joint) for
  // adjusted values.
  void pose(const FapValues& adjusted, std::span<float> weights,
            std::span<Eigen::Quaternionf> rotations) const;
};

struct RigOptions {
  double tolerance = 5e-5;  // of the mesh's height (bounding box y)
};

// The rig of a model's rules. Errors: a rigid-part rotation that is not one angle law times a
// weight in [0, 1] per vertex, or a vertex two rigid-part joints turn.
Expected<Rig> make_rig(const Mesh& neutral, const RuleSet& rules, const RigOptions& options = {});

// Morph targets of one stream, not of a FAP: weights[f * targets.size() + k] is target k's weight
// at frame f.
struct RigStreamTargets {
  std::vector<RigTarget> targets;  // fap 0, named contact_1, contact_2, ...
  std::vector<float> weights;
  double largest_correction = 0;  // model units: the most the correction moves a vertex
  double largest_error = 0;       // model units: the farthest the targets leave a vertex from it
};

// The contacts on a stream. Lip contact (fae/rules/lip_contact.hpp) takes back, frame by frame,
// the part of each lip's motion that would pass through the other lip, and eyeball contact
// (fae/rules/eyeball_contact.hpp) puts lid skin that FAPs together take into an eyeball back on
// it: corrections that depend on all the frame's FAPs at once, so no FAP's target can hold them.
// On a given stream (values as the animator ran them, one per frame) the correction of each frame
// (the animator's positions with the contacts minus without) is taken back through each vertex's
// skin to the rest pose, where a morph target acts (skinning is linear, so it gives the
// correction back exactly), and the frames' corrections are written as a few targets with
// weights per frame: frames reduced by Gram-Schmidt, the frame with the largest remaining
// correction first, until no vertex of any frame is farther than half the rig's tolerance from
// its correction. Empty when the stream never brings the lips together or a lid into a ball.
RigStreamTargets contact_targets(const Rig& rig, const Mesh& neutral, const RuleSet& rules,
                                 std::span<const FapValues> values);

// A stream on the rig: values[i] from times[i] (seconds, increasing), and the stream's own targets
// (lip contact) with their weights per frame. The values are those the rules run with, as the
// animator adjusted them (Animator::animate's `adjusted`: joint limits, lid contact and the fold
// guard), or as Rig::adjusted adjusts values as sent (without the guard, which needs the mesh).
struct RigAnimation {
  std::string name;
  std::vector<float> times;
  std::vector<FapValues> values;
  RigStreamTargets stream_targets;
};

struct RigFileOptions {
  std::filesystem::path file;               // .glb, or .gltf with its .bin beside it
  std::map<std::string, Rgb> part_colours;  // as the renderer's
  std::string name = "fae_rig";
};

// Writes the rig (and the animation when given and not empty) as glTF 2.0. The report line names
// the file, its targets, joints, frames and size.
Expected<std::string> write_rig(const Rig& rig, const Mesh& neutral, const RigFileOptions& options,
                                const RigAnimation* animation = nullptr);

}  // namespace fae
