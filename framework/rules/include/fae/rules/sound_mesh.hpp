#pragma once
// Soundness of a posed mesh, as the conformance suites measure it: a face folds when its unit
// normal opposes the sum of its edge neighbours' (and did not at neutral, and is no fin or crease:
// a face with a neighbour back to back, within 30 degrees, or whose normal is within 15 degrees of
// opposing its neighbours' sum at neutral, is left to the second test; a rigid turn does not
// count), or when it has turned more than 90 degrees from its own neutral normal; an edge strains
// by |length / neutral length - 1| (docs/conformance.md).
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "fae/mesh/mesh.hpp"

namespace fae {

// The neutral mesh's faces with their edge neighbours and its edges, for the soundness test.
class SoundMesh {
 public:
  explicit SoundMesh(const Mesh& neutral);

  // Faces folded in the positions P (#V x 3) that were not folded at neutral, among `faces`.
  int folds(const MatrixX3d& P, const std::vector<int>& faces) const;
  // Whether any face among `faces` is folded so (folds() > 0, stopping at the first).
  bool any_fold(const MatrixX3d& P, const std::vector<int>& faces) const;
  // Faces among `faces` whose normal in P turned more than 90 degrees from their neutral normal
  // (a dot product below 0; degenerate faces left out).
  int turned(const MatrixX3d& P, const std::vector<int>& faces) const;
  // Largest |length / neutral length - 1| over `edges` (indices into edges()).
  double strain(const MatrixX3d& P, const std::vector<int>& edges) const;

  const Mesh& mesh() const { return mesh_; }
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }
  // `faces` and their edge neighbours (whose test reads them), sorted, once each.
  std::vector<int> with_neighbours(const std::vector<int>& faces) const;
  // Face f's edge neighbours, and whether the fold test leaves it out (folded, a fin or a crease
  // at neutral).
  std::span<const int> neighbours(int f) const {
    const std::size_t i = static_cast<std::size_t>(f);
    return {face_neighbours_.data() + face_offsets_[i],
            static_cast<std::size_t>(face_offsets_[i + 1] - face_offsets_[i])};
  }
  bool left_out(int f) const { return neutral_fold_[static_cast<std::size_t>(f)] != 0; }

 private:
  template <bool kFirst>
  int count_folds(const MatrixX3d& P, const std::vector<int>& faces) const;
  const Mesh& mesh_;
  std::vector<int> face_offsets_, face_neighbours_;  // compressed rows
  std::vector<char> neutral_fold_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<double> edge_length_;
  // folds()' scratch: face normals in the positions of the call stamped in normal_call_ (one
  // SoundMesh per thread).
  mutable std::vector<Eigen::Vector3d> normal_;
  mutable std::vector<std::uint32_t> normal_call_;
  mutable std::uint32_t call_ = 0;
  // with_neighbours()' scratch: the faces listed by the call stamped listing_.
  mutable std::vector<std::uint32_t> listed_;
  mutable std::uint32_t listing_ = 0;
};

}  // namespace fae
