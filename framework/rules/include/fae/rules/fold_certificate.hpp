#pragma once
// The fold certificate: how far a rule can go, alone, before a face of the mesh turns over, in
// closed form instead of a sweep (docs/movements.md, "The certificate").
//
// A face folds when its normal turns more than 90 degrees from its neutral normal n0. Along n0,
// a face's doubled area is A(F) = n0 . ((p_b - p_a) x (p_c - p_a)) at FAP value F. Within one
// interval of a displacement rule every vertex moves linearly in F, so A is a quadratic in F
// there (linear when the face's vertices move in one direction, as translate_axis's do: the
// quadratic term is n0 . (g1 x g2) with g1, g2 parallel); the first value, outward from 0, where
// A falls to margin x A(0) is a root, found per face and interval with one square root. The
// certified range is where no face of the rule reaches it.
//
// A rotation rule turns a face's vertices about one axis by angles linear in F per interval; a
// face whose vertices turn together turns rigidly and does not fold. The others are measured
// against their neutral normal turned by the mean of their vertices' angles (the margin), and
// against their neutral normal itself (within 75 degrees of it), sampled along F (64 values
// a side, each failure bisected): the only part of the certificate that samples.
#include <array>
#include <vector>

#include "fae/mesh/mesh.hpp"
#include "fae/rules/rule.hpp"
#include "fae/rules/sound_mesh.hpp"

namespace fae {

struct FoldOptions {
  // A face may keep, along its neutral normal, no less than this fraction of its neutral area:
  // the head-room for FAPs sent together and for the neighbour test.
  double margin = 0.2;
  int rotation_samples = 64;  // values a side where a rotation rule is sampled
  // Values a side where the range found is sampled with the suites' neighbour test (a face whose
  // normal opposes the sum of its neighbours': fae/rules/sound_mesh.hpp), which the area misses
  // at a crease; 0: not.
  int neighbour_samples = 16;
};

struct CertifiedRange {
  double low = 0, high = 0;  // no face of the rule reaches the margin between them
  int face_low = -1;         // the face that limits each side; -1 when none does within the search
  int face_high = -1;
  bool neighbour_low = false, neighbour_high = false;  // the neighbour test limits that side instead
};

// The neutral mesh's faces around each vertex, its normals and areas, for the certificate.
class FoldCertifier {
 public:
  explicit FoldCertifier(const Mesh& neutral);

  // The certified range of one rule alone, searched over [search_low, search_high] (<= 0 <= ).
  CertifiedRange certify(const Rule& rule, double search_low, double search_high,
                         const FoldOptions& options = {}) const;
  // The same over the given faces only (sorted; each with its vertices, in the rule or not).
  CertifiedRange certify(const Rule& rule, const std::vector<int>& faces, double search_low,
                         double search_high, const FoldOptions& options = {}) const;

  const Mesh& mesh() const { return mesh_; }

 private:
  // The faces touching any of the rule's vertices, and each vertex's index in the rule (-1: none).
  void touched(const Rule& rule, std::vector<int>& faces) const;
  CertifiedRange certify_displacement(const Rule& rule, const std::vector<int>& faces, double search_low,
                                      double search_high, double margin) const;
  CertifiedRange certify_rotation(const Rule& rule, const std::vector<int>& faces, double search_low,
                                  double search_high, const FoldOptions& options) const;
  // Narrows each side of `range` to where the neighbour test holds at its samples.
  void neighbour_test(const Rule& rule, const std::vector<int>& faces, const FoldOptions& options,
                      CertifiedRange& range) const;

  const Mesh& mesh_;
  std::vector<int> vertex_face_offsets_, vertex_faces_;
  std::vector<Eigen::Vector3d> cross0_;   // each face's (p_b - p_a) x (p_c - p_a) at neutral
  std::vector<double> area0_;             // its norm
  std::vector<Eigen::Vector3d> normal0_;  // and direction (0 for a degenerate face)
  mutable std::vector<int> slot_;         // vertex -> its index in the rule being certified, or -1
  SoundMesh sound_;
  mutable MatrixX3d posed_;  // neutral but for the rule being sampled
};

// The first t in [0, length] where alpha + beta t + gamma t^2 <= threshold (alpha > threshold),
// or a negative value when there is none: the certificate's root, exposed for its test.
double first_crossing(double alpha, double beta, double gamma, double threshold, double length);

}  // namespace fae
