#pragma once
// Joint limits: how far FAPs that move the same skin can go together. Each FAP alone is exact and
// certified over its working range (fae/rules/reach.hpp, fae/rules/fold_certificate.hpp), but two
// or three whose rules move a face in common (a brow's raise and squeeze, a lip corner's stretch and
// raise, a lid's close and its brow's lowering, the jaw and the lower lip) can still fold it between them
// when sent together near their ends. Along rays of the square of their working ranges (pairs) and the
// diagonals of the cube (triples), the rules together are one displacement rule in the ray's parameter, and
// the certificate says in closed form how far out each ray keeps every face; apply() draws the values of a
// frame that go further back along their ray (docs/movements.md, "Joint limits"). A FAP alone lies on an axis
// and is never drawn back.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "fae/core/fap_table.hpp"
#include "fae/rules/fold_certificate.hpp"
#include "fae/rules/rule.hpp"

namespace fae {

struct JointLimits {
  static constexpr int kAngles = 3;  // directions inside a quadrant: 22.5, 45 and 67.5 degrees
  struct Joint {
    int a = 0, b = 0;              // FAP numbers
    double a_low = 0, a_high = 0;  // their working ranges
    double b_low = 0, b_high = 0;
    // Per quadrant (a's sign, b's sign: --, -+, +-, ++) and direction: the fraction of the way
    // to the square's edge that stays sound (1 on the axes, not stored).
    std::array<float, 4 * kAngles> reach{};
  };
  // Three FAPs whose domains move a face in common (a brow's two raises and its squeeze), each
  // octant of their ranges' cube certified along kDirections rays: its diagonal and the three
  // with one component half way to the cube's faces (kTripleDirections).
  static constexpr int kDirections = 4;
  struct Triple {
    std::array<int, 3> fap{};
    std::array<double, 3> low{}, high{};
    // Per octant (signs of the three, first FAP's the high bit), per direction: the fraction of
    // the way to the cube's face that stays sound.
    std::array<float, 8 * kDirections> reach{};
  };
  std::vector<Joint> joints;
  std::vector<Triple> triples;

  bool empty() const { return joints.empty() && triples.empty(); }
  // Fills the gates from the joints and triples (make_joint_limits and the rule cache do, after
  // making or reading them); apply() reads every joint and triple in full without them.
  void index();
  // Draws each joint's pair, then each triple, of values (indexed by FAP number) back into
  // their sound region.
  void apply(FapValues& values) const noexcept {
    if (gates_.size() != joints.size() + triples.size()) {
      for (const Joint& j : joints)
        apply(j, values[static_cast<std::size_t>(j.a)], values[static_cast<std::size_t>(j.b)]);
      for (const Triple& t : triples)
        apply(t, {&values[static_cast<std::size_t>(t.fap[0])], &values[static_cast<std::size_t>(t.fap[1])],
                  &values[static_cast<std::size_t>(t.fap[2])]});
      return;
    }
    // Each FAP's fraction of its working range's end on its side, from the values as sent: a
    // joint only draws values back (toward 0, their signs kept), so a gate passing over what
    // these fractions leave inside its least reach passes over what apply() would leave as it is.
    std::array<double, kFapCount + 1> fraction{};
    for (std::size_t n = 0; n <= static_cast<std::size_t>(kFapCount); ++n)
      fraction[n] = fraction_of_end(values[n], low_[n], high_[n]);
    std::size_t g = 0;
    for (const Joint& j : joints) {
      const Gate& gate = gates_[g++];
      const double a = values[gate.fap[0]], b = values[gate.fap[1]];
      const int quadrant = (a > 0 ? 2 : 0) + (b > 0 ? 1 : 0);
      if (std::max(fraction[gate.fap[0]], fraction[gate.fap[1]]) <= gate.least[quadrant]) continue;
      apply(j, values[gate.fap[0]], values[gate.fap[1]]);
    }
    for (const Triple& t : triples) {
      const Gate& gate = gates_[g++];
      int octant = 0;
      for (std::size_t i = 0; i < 3; ++i) octant |= (values[gate.fap[i]] > 0 ? 4 : 0) >> i;
      if (std::max({fraction[gate.fap[0]], fraction[gate.fap[1]], fraction[gate.fap[2]]}) <=
          gate.least[octant])
        continue;
      apply(t, {&values[gate.fap[0]], &values[gate.fap[1]], &values[gate.fap[2]]});
    }
  }
  static void apply(const Joint& joint, double& a, double& b) noexcept;
  static void apply(const Triple& triple, std::array<double*, 3> values) noexcept;

 private:
  // What apply() reads of a joint or triple before the joint itself: its FAPs and, per quadrant or
  // octant, the least fraction of the way to its ends that a ray of it keeps (min(1, its least
  // stored reach): inside it, apply(joint) leaves the values as they are). Compact, so that the
  // frame passes over the joints it leaves (most, most frames) reading 36 bytes each.
  struct Gate {
    std::array<std::uint8_t, 3> fap{};
    std::array<float, 8> least{};
  };
  std::vector<Gate> gates_;
  std::array<double, kFapCount + 1> low_{}, high_{};  // each FAP's working range, as its joints have it
  static double fraction_of_end(double value, double low, double high) noexcept {
    const double v = std::clamp(value, low, high), end = v < 0 ? -low : high;
    return v == 0 || !(end > 0) ? 0.0 : std::abs(v) / end;
  }
};

// The joints of a rule set (rules in any order): pairs and triples of rules (but the head's) that
// move a face in common.
// The directions of a triple's rays within an octant, as fractions of each FAP's end (largest
// component 1).
inline constexpr std::array<std::array<double, 3>, JointLimits::kDirections> kTripleDirections{
    {{1, 1, 1}, {1, 1, 0.5}, {1, 0.5, 1}, {0.5, 1, 1}}};

JointLimits make_joint_limits(const std::vector<Rule>& rules, const FoldCertifier& certifier);

// A rule as a displacement rule: itself, or a turn as the piecewise-linear path through its
// vertices' places at its borders (the chord of each interval; rotation rules are tabulated finely
// enough that the chords stay near the arcs). What the rigid-parts and local stages do is then the
// sum of their rules' displacements, as the joints read it. Only the intervals that meet [low, high]
// (low <= 0 <= high) are kept, its outer ones extending past them as a rule's do: the joints read a
// rule over its working range alone (a jaw's turn is tabulated to six times it).
Rule as_displacement(const Rule& rule, const Mesh& neutral,
                     double low = -std::numeric_limits<double>::infinity(),
                     double high = std::numeric_limits<double>::infinity());

// The rules of several FAPs along the ray of values F_i = rate_i t, t in [0, 1], as one
// displacement rule in t (its borders where any of theirs is crossed): what the certificate of a
// joint reads. Displacement rules only.
// Only the vertices in `keep` when it is given.
Rule along_ray(std::span<const Rule* const> rules, std::span<const double> rates,
               const std::vector<std::int32_t>* keep = nullptr);

// What along_ray reads of the rules that is the same for every ray of theirs: the vertices the
// ray's rule moves (sorted) and, per rule, (its index of a vertex, the ray's index of it). `keep`:
// only those vertices (any order); `index`: scratch for many calls, per mesh vertex -1 (left so).
struct RayPlan {
  std::vector<std::int32_t> vertices;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> places;
};
RayPlan plan_ray(std::span<const Rule* const> rules, const std::vector<std::int32_t>* keep = nullptr,
                 std::vector<std::int32_t>* index = nullptr);
Rule along_ray(std::span<const Rule* const> rules, std::span<const double> rates, const RayPlan& plan);

}  // namespace fae
