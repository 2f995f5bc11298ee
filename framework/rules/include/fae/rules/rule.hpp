#pragma once
// An animation rule: how one FAP moves the vertices of its domain, as plain data that the
// animator runs and a cache can store. It has the form of the standard's FaceDefMesh: the
// FAP's value axis is cut at increasing borders (0 among them) into intervals, and each
// vertex has one entry per interval; the effect of value F is the sum, over the intervals
// between 0 and F, of (the part of the interval covered) x (its entry). Values beyond the
// outer borders extend the outer intervals.
//   displacement: entry = xyz model units per FAP unit (3 floats);
//   rotation:     entry = radians per FAP unit about axis through pivot (1 float).
// A separable rule stores one profile for all vertices and a scale per vertex instead: the
// entry of vertex i in interval k is scale_i x profile_k (a jaw whose every vertex turns by its
// weight times one angle law needs #intervals + #vertices floats, not their product).
// Between `low` and `high` the movement does exactly what the FAP specifies; beyond them the
// rule holds its effect (zero entries in the outer intervals): where the movement's own law
// ends (the jaw's chin at the bottom of its circle) or where the face would fold
// (fae/rules/rule_generation.hpp).
// Rules run by stage: rigid parts (eyeballs, jaw, tongue), then local skin deformation
// (added to the result), then the head.
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace fae {

enum class RuleKind : std::uint8_t { displacement, rotation };
enum class RuleStage : std::uint8_t { rigid_parts = 0, local = 1, head = 2 };

struct Rule {
  int fap = 0;
  RuleKind kind = RuleKind::displacement;
  RuleStage stage = RuleStage::local;
  std::vector<float> borders;          // FAP values, increasing, containing 0; >= 2 entries
  std::vector<std::int32_t> vertices;  // the domain
  // Vertex-major. Not separable: vertices.size() x intervals x entry_size() (the entries).
  // Separable: vertices.size() x entry_size() (each vertex's scale).
  std::vector<float> table;
  std::vector<float> profile;                           // separable: intervals() floats; empty otherwise
  Eigen::Vector3f axis{1, 0, 0};                        // rotation: unit axis
  Eigen::Vector3f pivot{0, 0, 0};                       // rotation: a point on the axis
  float low = -std::numeric_limits<float>::infinity();  // exact range (see above); low <= 0 <= high
  float high = std::numeric_limits<float>::infinity();

  int intervals() const { return static_cast<int>(borders.size()) - 1; }
  int entry_size() const { return kind == RuleKind::displacement ? 3 : 1; }
  bool separable() const { return !profile.empty(); }
  // Floats of `table` per vertex.
  std::size_t vertex_stride() const {
    return static_cast<std::size_t>(separable() ? entry_size() : intervals() * entry_size());
  }
  // Component c of vertex i's entry in interval k.
  float entry(std::size_t i, int k, int c) const {
    const std::size_t e = static_cast<std::size_t>(entry_size());
    return separable() ? table[i * e + static_cast<std::size_t>(c)] * profile[static_cast<std::size_t>(k)]
                       : table[(i * static_cast<std::size_t>(intervals()) + static_cast<std::size_t>(k)) * e +
                               static_cast<std::size_t>(c)];
  }
};

}  // namespace fae

#include <span>

#include "fae/mesh/mesh.hpp"

namespace fae {

// For value F, how much of each interval lies between 0 and F, signed (the FaceDefMesh
// weights): the effect of F is sum_k coverage[k] * entry[k]. Values beyond the outer
// borders extend the outer intervals. coverage.size() == rule.intervals().
void interval_coverage(const Rule& rule, double value, std::span<double> coverage);

// Applies one rule alone to V (model positions, #V x 3), the plain way: displacements are
// added, rotations turn each vertex about the axis by its angle. The reference the animator
// is tested against.
void apply_rule_reference(const Rule& rule, double value, MatrixX3d& V);

// Where the rule alone puts one vertex (at `neutral`) at value F: the reference's effect on that
// vertex only; `neutral` when the rule does not move it.
Eigen::Vector3d rule_effect(const Rule& rule, int vertex, const Eigen::Vector3d& neutral, double value);

// Where the rule puts its i-th vertex, at p before it, for the value whose interval_coverage is
// `coverage`: what apply_rule_reference and rule_effect do to one vertex.
Eigen::Vector3d rule_place(const Rule& rule, std::size_t i, const Eigen::Vector3d& p,
                           std::span<const double> coverage);

// Makes the rule hold its effect for values below low and above high (low <= 0 <= high): a
// border is put at each limit (when not one already) and the entries of the intervals past it
// are zeroed; the exact range narrows to [low, high]. A limit beyond the exact range changes
// nothing on its side; one at it zeroes what the movement left past it; an infinite one skips.
void hold_outside(Rule& rule, float low, float high);

// One rule of two made by the same movement with different weights: `negative`'s intervals below 0
// and `positive`'s above it (each side's borders its own; a vertex in only one of them does nothing
// on the other side). Each side of a FAP can then carry its own weights: a brow lowered presses
// the skin toward the eye, raised it stretches it (fae/rules/rule_generation.hpp). Both of one kind,
// neither separable.
Rule join_sides(const Rule& negative, const Rule& positive);

// A rotation rule as one angle law times a weight per vertex: profile (radians per FAP unit, per
// interval) and scale (per vertex of the domain, largest |scale| = 1); false when its vertices'
// angle tables are not proportional (within 1e-6 of the largest), or it is a displacement. What
// the animator fuses and the rig (fae/rig/rig.hpp) turns as a joint.
bool turn_profile(const Rule& rule, std::vector<float>& profile, std::vector<float>& scale);

// A FAP's exact range over all its rules: the intersection of theirs ([-inf, inf] when it has
// none), so between its ends every rule of the FAP does exactly what the FAP specifies.
std::array<double, 2> exact_range(std::span<const Rule> rules, int fap);

}  // namespace fae
