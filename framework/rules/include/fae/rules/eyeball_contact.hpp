#pragma once
// Eyeball contact: the lids slide over the eyeball, never into it. Each rule keeps its lid skin
// outside the ball alone (the certificate, the lids' turn about the ball), but FAPs sent together
// can take it in (an upper lid's close with its brow lowered and squeezed: 1-6% of the ball's
// radius in the corpus and the expressions). After the local stage, before the head turns, a lid
// vertex (of the lid FAPs' rules, 19/21 on the left ball, 20/22 on the right) nearer the ball's
// centre than min(radius, its neutral distance) is put back on that sphere along the line from the
// centre, as the suites measure it. The ball's centre is the pivot of its turns (23/25, 24/26),
// moved by its thrust (27, 28) as the thrust's rule moves the ball; the radius is the median
// distance of the ball's vertices from it (fae::body_radius). Derived from the rules and the mesh;
// applied with no allocation (docs/movements.md, "Eyeball contact").
#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "fae/core/fap_table.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/rules/rule.hpp"

namespace fae {

struct EyeballContact {
  struct Ball {
    Eigen::Vector3f centre{0, 0, 0};  // neutral
    float radius = 0;
    int thrust = 0;                  // FAP number, 0: none
    std::vector<float> borders;      // the thrust rule's, and the ball's displacement at each
    std::vector<float> at;           // 3 floats a border
    std::size_t first = 0, end = 0;  // its lid vertices: lids[first, end)
  };
  struct Lid {
    std::int32_t vertex = 0;
    float allowed = 0;  // min(radius, neutral distance from the centre)
  };
  std::vector<Ball> balls;
  std::vector<Lid> lids;

  bool empty() const { return lids.empty(); }
  // Puts lid vertices back on their ball's sphere in `positions` (3 floats a vertex, before the
  // head's turn) for the values the rules ran with.
  void apply(const FapValues& values, std::span<float> positions) const noexcept;
  // The ball's centre at those values.
  Eigen::Vector3f centre(const Ball& ball, const FapValues& values) const noexcept;
};

// The contact of a rule set: a ball per eye whose turn rules (23 or 25; 24 or 26) are there, with
// the vertices of that eye's lid rules within three radii of its centre. Empty without them.
EyeballContact make_eyeball_contact(const Mesh& neutral, const std::vector<Rule>& rules);

}  // namespace fae
