#pragma once
// Reach: weights that carry a FAP's working range without folding the face (docs/weighting.md,
// "Reach"). Any weighting plugin's weights go through it before the movement makes the rule.
//
// To first order a FAP at value F moves vertex i by w_i D_i(F), D_i being the movement's whole
// effect there (a translation: the feature point's displacement; a rotation: the first-order turn
// of p_i by the feature point's angle). A face (a, b, c), E1 = p_b - p_a, E2 = p_c - p_a, of doubled area A0
// along its neutral unit normal n0 then keeps, along n0,
//     A = A0 + w_a g_a + w_b g_b + w_c g_c,
//     g_a = -n0 . (E1 x D_a + D_a x E2),   g_b = n0 . (D_b x E2),   g_c = n0 . (E1 x D_c),
// exactly so for a translation (every D equal: the area is then linear in F, the certificate's
// A0 + F B). A weight that falls too fast in the direction the skin is pushed makes A small or
// negative: the fold. reach() raises weights, never lowers them, until every face keeps
// A >= margin A0 at each end of the working range: in a face that falls short, the vertex whose
// weight helps most (largest g) is raised by just what the face needs (at most to 1), round after
// round from the vertices raised last, until no face falls short. So a fall-off grows with the
// travel (a linear fall-off of length L folds at travel L: it becomes at least travel / (1 -
// margin) long), and the fall-off across the motion, which only shears, is the weighting's own.
// No vertex is raised above the face's highest weight (the vertex that pushes it); with
// ReachOptions::common_level the helpers are raised to one common level instead (the least that
// meets the face), which widens a fall-off where the least raise narrows it to a ridge. With a strain
// limit s, each edge's lower end is also raised to w_high - s |E| / |D| where below it, so that no
// edge stretches past 1 + s of its length there (the skin behind the motion).
// Vertices outside the domain are raised too, and join it, where they may move: not on a rigid
// part, within the FAP's region, not across a hard contour (the other lip, the other lid).
#include <Eigen/Core>
#include <span>
#include <vector>

#include "fae/mesh/mesh.hpp"
#include "fae/mesh/mesh_topology.hpp"
#include "fae/rules/rule.hpp"

namespace fae {

// The movement's whole effect (weight 1) at one end of the working range, as reach() reads it.
struct ReachEnd {
  bool rotation = false;
  Eigen::Vector3d displacement = Eigen::Vector3d::Zero();                            // a translation
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX(), pivot = Eigen::Vector3d::Zero();  // a rotation
  double angle = 0;

  Eigen::Vector3d effect(const Eigen::Vector3d& p) const;  // D at p
};

// The ends of a rule at FAP values `low` and `high`, read at its feature point (whose weight is 1):
// a displacement rule gives the point's displacement, at each end and, before each end, at each
// border where the point's path turns (a surface-following slide; every vertex moving by its
// weight times that path, a face is least at a border or an end); a rotation rule its angle about
// the rule's axis (for the eyelids, whose vertices each turn by their own angle, a first-order
// stand-in). An end at 0 is left out.
std::vector<ReachEnd> reach_ends(const Rule& rule, int feature_vertex, const Eigen::Vector3d& feature_point,
                                 double low, double high);

// Where reach() may move a vertex outside the domain.
struct ReachRegion {
  std::span<const char> blocked;                     // per mesh vertex: 1 never (a rigid part)
  std::span<const int> excluded;                     // sorted: across a hard contour
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // the feature point
  double radius = 0;                                 // the FAP's region about it
};

struct ReachOptions {
  double margin = 0.5;  // the fraction of its area a face keeps at a working-range end
  double strain = 0;    // an edge stretches by at most this fraction of its length there; 0: any
  // How a face that falls short is met: false, its helpers raised in proportion to their g (the
  // least raise in the sum of squares); true, every helper below a common level raised to it (the
  // least such level), which widens a fall-off where the other lets a ridge of weight run on.
  bool common_level = false;
  // Before the faces are met, each vertex that may move raised to the mean of its neighbours'
  // weights where that is more, this many times over: a smoother, wider fall-off (0: none).
  int smooth = 0;
  int max_rounds = 100000;
};

struct ReachReport {
  int raised = 0;  // domain vertices raised
  int added = 0;   // vertices added to the domain
  int rounds = 0;
  int unmet = 0;  // (face, end) pairs no raise could meet in the last round that saw them
};

// The neutral mesh's faces around each vertex, their normals and areas, and scratch space.
class ReachMesh {
 public:
  explicit ReachMesh(const Mesh& neutral);

  // Raises `weights` over `domain` (parallel arrays; the domain grows, new vertices appended in
  // increasing order) as above.
  ReachReport reach(std::span<const ReachEnd> ends, const ReachRegion& region, const ReachOptions& options,
                    std::vector<int>& domain, std::vector<float>& weights) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  const Mesh& mesh_;
  VertexFaces faces_;
  VertexAdjacency adjacency_;
  std::vector<Eigen::Vector3d> normal_;    // unit neutral normal per face
  std::vector<double> area_;               // doubled neutral area per face
  mutable std::vector<int> slot_;          // vertex -> index in the domain being raised, or -1
  mutable std::vector<int> face_stamp_;    // the last examine() call that read each face
  mutable std::vector<char> vertex_mark_;  // smoothing: listed in this pass (0 between passes)
  mutable int stamp_ = 0;
};

}  // namespace fae
