#pragma once
// An animation rule: how one FAP moves the vertices of its domain, as plain data that the
// animator runs and a cache can store. It has the form of the standard's FaceDefMesh: the
// FAP's value axis is cut at increasing borders (0 among them) into intervals, and each
// vertex has one entry per interval; the effect of value F is the sum, over the intervals
// between 0 and F, of (the part of the interval covered) x (its entry). Values beyond the
// outer borders extend the outer intervals.
//   displacement: entry = xyz model units per FAP unit (3 floats);
//   rotation:     entry = radians per FAP unit about axis through pivot (1 float).
// Rules run by stage: rigid parts (eyeballs, jaw, tongue), then local skin deformation
// (added to the result), then the head.
#include <Eigen/Core>
#include <cstdint>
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
  std::vector<float> table;            // vertex-major: vertices.size() x intervals x (3 or 1)
  Eigen::Vector3f axis{1, 0, 0};       // rotation: unit axis
  Eigen::Vector3f pivot{0, 0, 0};      // rotation: a point on the axis

  int intervals() const { return static_cast<int>(borders.size()) - 1; }
  int entry_size() const { return kind == RuleKind::displacement ? 3 : 1; }
};

}  // namespace fae

#include <span>

#include "fae/mesh.hpp"

namespace fae {

// For value F, how much of each interval lies between 0 and F, signed (the FaceDefMesh
// weights): the effect of F is sum_k coverage[k] * entry[k]. Values beyond the outer
// borders extend the outer intervals. coverage.size() == rule.intervals().
void interval_coverage(const Rule& rule, double value, std::span<double> coverage);

// Applies one rule alone to V (model positions, #V x 3), the plain way: displacements are
// added, rotations turn each vertex about the axis by its angle. The reference the animator
// is tested against.
void apply_rule_reference(const Rule& rule, double value, MatrixX3d& V);

}  // namespace fae
