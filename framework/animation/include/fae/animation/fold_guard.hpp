#pragma once
// The fold guard: what the certificates leave to the frame. Each FAP alone is certified over its
// working range (fae/rules/fold_certificate.hpp) and pairs and triples of FAPs that move the same
// skin are drawn back along rays of their ranges (fae/rules/joint_limit.hpp); more FAPs at once on
// one patch of skin (an eye's lid, its brow's three raises and its squeeze; a lip corner's five)
// can still turn a face over between them. Each frame, on the posed mesh (the head's turn included),
// every face that two or more rules (not the head's) move and a FAP of the frame moves is tested:
// it is turned over when its normal has a negative dot product with its neutral normal (as the
// suites and the outside check count it); and where a crease is (a face whose normal is
// less than kWatchDegrees from square to the sum of its neighbours' at neutral: the mouth corners,
// the lid margins) and the face tilts by more than half that margin, or anywhere when it tilts by
// more than kTiltDegrees, the face and its neighbours are tested as the suites' neighbour test tests them
// (fae/rules/sound_mesh.hpp: folded when a unit normal opposes the sum of its edge neighbours'). When one
// fails, the animator draws the FAPs that move those faces back together, by the largest common factor that
// leaves none (docs/movements.md, "Fold guard").
#include <bitset>
#include <cstdint>
#include <span>
#include <vector>

#include "fae/core/fap_table.hpp"
#include "fae/mesh/mesh.hpp"
#include "fae/rules/rule.hpp"

namespace fae {

using FapMask = std::bitset<kFapCount + 1>;  // bit n: FAP n

class FoldGuard {
 public:
  FoldGuard() = default;
  // The faces of `neutral` that two or more rules move (the head's turns left out: they turn the
  // whole head rigidly).
  FoldGuard(const Mesh& neutral, const std::vector<Rule>& rules);

  bool empty() const { return faps_.empty(); }
  std::size_t face_count() const { return faps_.size(); }
  static constexpr double kWatchDegrees = 75;  // the neighbour test watches faces of smaller margin
  static constexpr double kTiltDegrees = 60;   // and every face tilted further than this
  // Whether any of the faces that `active` FAPs move is turned over or folded in the positions `p`
  // (3 floats a vertex); `moving` gets the active FAPs that move those faces.
  bool turned(std::span<const float> p, const FapMask& active, FapMask& moving) const noexcept;

 private:
  std::vector<std::int32_t> corners_;  // 3 vertices a face
  std::vector<float> normals_;         // 3 floats a face: its neutral normal, unnormalised
  std::vector<FapMask> faps_;          // a face's FAPs: those whose rules move one of its vertices
  std::vector<float> tilt_;            // |n0|^2 cos^2(its trigger tilt): tilted beyond it when below
  std::vector<std::int32_t> face_;     // the watched face's index in the mesh
  // The neighbour test (fae/rules/sound_mesh.hpp) over the whole mesh: each face's corners, its
  // edge neighbours (compressed rows) and whether the test leaves it out.
  std::vector<std::int32_t> mesh_corners_;
  std::vector<std::uint32_t> neighbour_offsets_;
  std::vector<std::int32_t> neighbours_;
  std::vector<char> left_out_;
  bool folded(const float* p, std::int32_t f) const noexcept;
};

}  // namespace fae
