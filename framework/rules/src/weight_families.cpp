#include "fae/rules/weight_families.hpp"

#include <algorithm>
#include <map>

namespace fae {

std::span<const std::vector<int>> weight_families() {
  static const std::vector<int> families[] = {
      {31, 33, 35},  // left brow, raised
      {32, 34, 36},  // right brow, raised
      // The lips, vertically: inner contour (2.x) and outer (8.x), upper and lower. The
      // domains keep upper and lower apart; the corners belong to both.
      {4, 5, 8, 9, 10, 11, 12, 13, 51, 52, 55, 56, 57, 58, 59, 60},
      {6, 53},  // left lip corner, stretched (inner, outer)
      {7, 54},  // right lip corner, stretched
  };
  return families;
}

void share_families(const FaceModel& model, const std::array<std::vector<int>, kFapCount + 1>& domains,
                    std::array<std::vector<float>, kFapCount + 1>& weights) {
  struct Member {
    int fap;
    Eigen::Vector3d point;
    int point_vertex;
  };
  struct Slot {
    std::size_t member, index;  // into members, and into the member's domain
  };
  std::vector<Member> members;
  std::vector<double> phi;
  for (const std::vector<int>& family : weight_families()) {
    members.clear();
    std::map<int, std::vector<Slot>> at;  // vertex -> the members whose domain holds it
    for (int n : family) {
      const auto& dom = domains[static_cast<std::size_t>(n)];
      const auto& w = weights[static_cast<std::size_t>(n)];
      const int fpv = model.vertex_of(fap_info(n).feature_point);
      if (dom.empty() || w.size() != dom.size() || fpv < 0) continue;
      members.push_back({n, model.mesh.V.row(fpv).transpose(), fpv});
      for (std::size_t i = 0; i < dom.size(); ++i) at[dom[i]].push_back({members.size() - 1, i});
    }
    for (const auto& entry : at) {
      const auto v = entry.first;  // (a plain name: clang 14 cannot capture a structured binding)
      const auto& slots = entry.second;
      if (slots.size() < 2) continue;
      float envelope = 0;
      for (const Slot& s : slots)
        envelope = std::max(envelope, weights[static_cast<std::size_t>(members[s.member].fap)][s.index]);
      // A member's own feature point is wholly its own.
      const auto own = std::find_if(slots.begin(), slots.end(),
                                    [&](const Slot& s) { return members[s.member].point_vertex == v; });
      const Eigen::Vector3d p = model.mesh.V.row(v).transpose();
      phi.assign(slots.size(), 0.0);
      double sum = 0;
      for (std::size_t k = 0; k < slots.size(); ++k) {
        const Member& m = members[slots[k].member];
        const double w = weights[static_cast<std::size_t>(m.fap)][slots[k].index];
        const double d2 = (p - m.point).squaredNorm();
        phi[k] = own != slots.end() ? (slots.begin() + std::ptrdiff_t(k) == own ? 1.0 : 0.0)
                 : d2 > 0           ? w / d2
                                    : w;
        sum += phi[k];
      }
      if (!(sum > 0)) continue;
      for (std::size_t k = 0; k < slots.size(); ++k)
        weights[static_cast<std::size_t>(members[slots[k].member].fap)][slots[k].index] =
            static_cast<float>(envelope * phi[k] / sum);
    }
  }
}

}  // namespace fae
