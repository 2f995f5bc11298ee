#pragma once
// The per-frame animator: FAP values in, vertex positions out, over arrays precomputed from the
// rules — no allocation and no virtual call per frame, one pass per rule (rotations that share
// their vertices, weights and pivot, such as an eyeball's yaw and pitch or the head's three
// turns, in one pass).
//
// Order: the rigid-parts stage turns the neutral positions (eyeballs, jaw with what it
// carries); the local stage adds each rule's displacement from the neutral position; the head
// stage turns everything. A vertex a rotation moves with weight w between 0 and 1 turns by
// w times the full turn, about the same axis. Lip contact (fae/rules/lip_contact.hpp) and eyeball
// contact (fae/rules/eyeball_contact.hpp) run between the local and the head stage; joint limits
// (fae/rules/joint_limit.hpp) and lid contact (fae/rules/lid_contact.hpp) adjust the values first, and the
// fold guard (fae/animation/fold_guard.hpp) draws back FAPs sent together that would still turn a face over.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fae/animation/fold_guard.hpp"
#include "fae/core/fap_table.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/rules/eyeball_contact.hpp"
#include "fae/rules/rule_generation.hpp"

namespace fae {

struct AnimatorOptions {
  bool eyeball_contact = true;  // lids kept out of the eyeballs (fae/rules/eyeball_contact.hpp)
  bool fold_guard = true;       // fae/animation/fold_guard.hpp
};

class Animator {
 public:
  Animator(const Mesh& neutral, const RuleSet& rules, const AnimatorOptions& options = {});

  std::size_t vertex_count() const { return neutral_.size() / 3; }
  std::span<const float> neutral() const { return neutral_; }
  // Writes 3 floats per vertex. out.size() must be 3 * vertex_count(). Returns whether the fold
  // guard drew FAPs back; `adjusted`, when given, gets the values the rules ran with (after joint
  // limits, lid contact and the guard).
  bool animate(const FapValues& values, std::span<float> out, FapValues* adjusted = nullptr) const noexcept;
  // The rules at values already adjusted (as animate's `adjusted`), with lip contact, without
  // joint limits, lid contact or the guard.
  void pose(const FapValues& adjusted, std::span<float> out) const noexcept;
  const FoldGuard& fold_guard() const { return guard_; }
  static constexpr int kGuardHalvings = 8;  // t to 1/256

 private:
  enum class Pass : std::uint8_t { displace, displace_shared, rotate_each, rotate_shared };
  struct Compiled {
    Pass pass;
    RuleStage stage;
    int fap[3] = {0, 0, 0};  // rotate_shared: up to three fused rules, applied in this order
    int rules = 1;
    std::vector<float> borders[3];
    int zero = 0;  // displace: the index of border 0 in borders[0]
    std::vector<std::int32_t> vertices;
    // Interval-major tables. displace: per interval k, per vertex, 3 floats of slope (units per
    // FAP unit) and, per border j, 3 floats of the effect at that border. rotate_each: the same
    // with 1 float (radians). rotate_shared: per fused rule a profile (slope per interval, angle
    // per border), and one scale per vertex.
    std::vector<float> slope[3], at_border[3];
    std::vector<float> scale;
    // rotate_shared: the vertices of scale 1 in runs [first, last) of `vertices` whose mesh
    // indices follow on (turned rigidly, one matrix for all), and the indices i of the others of
    // scale above 0 (each turned by its own angle).
    std::vector<std::array<std::uint32_t, 2>> rigid_runs;
    std::vector<std::uint32_t> bending;
    Eigen::Vector3f axis[3] = {Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX(), Eigen::Vector3f::UnitX()};
    Eigen::Vector3f pivot = Eigen::Vector3f::Zero();
  };
  // Where value F lies on a rule's borders: the border at or below it (`at`, the last when beyond),
  // the interval whose slope runs on from there (`slope`: the last interval beyond the last border)
  // and F's distance from that border.
  struct Place {
    int at = 0, slope = 0;
    float offset = 0;
  };
  static Place locate(const std::vector<float>& borders, double value) noexcept;
  static void apply(const Compiled& c, const FapValues& values, float* out, const float* neutral) noexcept;
  bool guard(FapValues& values, std::span<float> out) const noexcept;
  static void turn_vertex(const Compiled& c, const Eigen::Matrix3f& R, float* out, const float* neutral,
                          std::size_t vertex) noexcept;

  std::vector<float> neutral_;
  std::vector<Compiled> passes_;
  std::size_t first_head_pass_ = 0;  // where the head stage starts in passes_
  LipContact lip_contact_;
  EyeballContact eyeball_contact_;
  LidContact lid_contact_;
  JointLimits joints_;
  FoldGuard guard_;
};

// The same result computed the plain way (double precision, rule by rule, exact angles) from the
// values the rules run with (Animator::animate's `adjusted`): the reference the animator's posing
// is tested against.
MatrixX3d animate_reference(const Mesh& neutral, const RuleSet& rules, const FapValues& values);

}  // namespace fae
