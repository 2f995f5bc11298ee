#include "fae/animation/fold_guard.hpp"

#include <Eigen/Geometry>

namespace fae {

FoldGuard::FoldGuard(const Mesh& neutral, const std::vector<Rule>& rules) {
  const std::size_t nv = static_cast<std::size_t>(neutral.V.rows());
  std::vector<FapMask> moved_by(nv);
  for (const Rule& r : rules) {
    if (r.stage == RuleStage::head || r.fap < 1 || r.fap > kFapCount) continue;
    for (std::int32_t v : r.vertices)
      if (v >= 0 && static_cast<std::size_t>(v) < nv)
        moved_by[static_cast<std::size_t>(v)].set(std::size_t(r.fap));
  }
  for (Eigen::Index f = 0; f < neutral.F.rows(); ++f) {
    std::int32_t v[3];
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      v[k] = neutral.F(f, k);
      valid = valid && v[k] >= 0 && static_cast<std::size_t>(v[k]) < nv;
    }
    if (!valid) continue;
    const FapMask faps =
        moved_by[std::size_t(v[0])] | moved_by[std::size_t(v[1])] | moved_by[std::size_t(v[2])];
    if (faps.count() < 2) continue;  // one rule alone is certified
    const Eigen::Vector3d a = neutral.V.row(v[0]), b = neutral.V.row(v[1]), c = neutral.V.row(v[2]);
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.squaredNorm() > 0) || !n.allFinite()) continue;  // degenerate: no normal to turn
    corners_.insert(corners_.end(), v, v + 3);
    for (int k = 0; k < 3; ++k) normals_.push_back(static_cast<float>(n[k]));
    faps_.push_back(faps);
  }
}

bool FoldGuard::turned(std::span<const float> p, const FapMask& active, FapMask& moving) const noexcept {
  bool any = false;
  const float* P = p.data();
  const std::int32_t* v = corners_.data();
  const float* n0 = normals_.data();
  for (std::size_t f = 0; f < faps_.size(); ++f, v += 3, n0 += 3) {
    const float* a = P + 3 * static_cast<std::size_t>(v[0]);
    const float* b = P + 3 * static_cast<std::size_t>(v[1]);
    const float* c = P + 3 * static_cast<std::size_t>(v[2]);
    const float ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const float wx = c[0] - a[0], wy = c[1] - a[1], wz = c[2] - a[2];
    const float nx = uy * wz - uz * wy, ny = uz * wx - ux * wz, nz = ux * wy - uy * wx;
    if (!(nx * n0[0] + ny * n0[1] + nz * n0[2] < 0)) continue;
    const FapMask by = faps_[f] & active;
    if (by.none()) continue;  // not moved this frame: turned as it was at neutral
    moving |= by;
    any = true;
  }
  return any;
}

}  // namespace fae
