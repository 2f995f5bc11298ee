#include "fae/animation/fold_guard.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "fae/rules/sound_mesh.hpp"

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
  const SoundMesh sound(neutral);
  neighbour_offsets_.push_back(0);
  auto unit_normal = [&](int g) -> Eigen::Vector3d {
    const Eigen::Vector3d a = neutral.V.row(neutral.F(g, 0)), b = neutral.V.row(neutral.F(g, 1)),
                          c = neutral.V.row(neutral.F(g, 2));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    return n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::Zero();
  };
  // Each face's neutral margin for the neighbour test: 90 degrees less the angle between its normal
  // and the sum of its neighbours'. The test watches the faces whose margin is below
  // kWatchDegrees (creases: the mouth corners, the lid margins), where a fold by it needs no face
  // to turn far; elsewhere a fold by it needs a face to turn about 90 degrees from its neighbours
  // (not quite: three neighbours turned apart can sum against a face that has turned less), so
  // those tests run once a face tilts past kTiltDegrees.
  std::vector<double> margin(std::size_t(neutral.F.rows()), 180.0);
  for (Eigen::Index g = 0; g < neutral.F.rows(); ++g) {
    bool valid = true;
    for (int k = 0; k < 3; ++k)
      valid = valid && neutral.F(g, k) >= 0 && static_cast<std::size_t>(neutral.F(g, k)) < nv;
    if (!valid || sound.left_out(int(g))) continue;
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (int q : sound.neighbours(int(g))) m += unit_normal(q);
    const double c = m.norm() > 0 ? unit_normal(int(g)).dot(m) / m.norm() : 1.0;
    margin[std::size_t(g)] = 90.0 - std::acos(std::clamp(c, -1.0, 1.0)) * 180 / 3.14159265358979323846;
  }
  auto watched = [&](int g) { return margin[std::size_t(g)] < kWatchDegrees; };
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
    // Tilted beyond half the least margin of the watched neighbour tests its normal enters (its
    // own and its neighbours'), or beyond kTiltDegrees: then those tests run.
    double tilt = kTiltDegrees;
    if (watched(int(f))) tilt = margin[std::size_t(f)] / 2;
    for (int g : sound.neighbours(int(f)))
      if (watched(g)) tilt = std::min(tilt, margin[std::size_t(g)] / 2);
    const double cos_tilt = std::cos(std::max(tilt, 1.0) * 3.14159265358979323846 / 180);
    tilt_.push_back(static_cast<float>(n.squaredNorm() * cos_tilt * cos_tilt));
    face_.push_back(static_cast<std::int32_t>(f));
  }
  if (faps_.empty()) return;
  for (Eigen::Index f = 0; f < neutral.F.rows(); ++f) {
    bool valid = true;
    for (int k = 0; k < 3; ++k) {
      mesh_corners_.push_back(neutral.F(f, k));
      valid = valid && neutral.F(f, k) >= 0 && static_cast<std::size_t>(neutral.F(f, k)) < nv;
    }
    left_out_.push_back(!valid || sound.left_out(int(f)));
    for (int g : sound.neighbours(int(f))) neighbours_.push_back(g);
    neighbour_offsets_.push_back(static_cast<std::uint32_t>(neighbours_.size()));
  }
}

// The suites' neighbour test of mesh face f: its unit normal against the sum of its edge
// neighbours'.
bool FoldGuard::folded(const float* p, std::int32_t f) const noexcept {
  if (left_out_[std::size_t(f)]) return false;
  auto normal = [&](std::int32_t g, float* n) {
    const std::int32_t* v = mesh_corners_.data() + 3 * std::size_t(g);
    const float *a = p + 3 * std::size_t(v[0]), *b = p + 3 * std::size_t(v[1]),
                *c = p + 3 * std::size_t(v[2]);
    const float ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
    const float wx = c[0] - a[0], wy = c[1] - a[1], wz = c[2] - a[2];
    n[0] = uy * wz - uz * wy, n[1] = uz * wx - ux * wz, n[2] = ux * wy - uy * wx;
    const float l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    if (l > 0) n[0] /= l, n[1] /= l, n[2] /= l;
  };
  float n[3], m[3] = {0, 0, 0}, g[3];
  normal(f, n);
  for (std::uint32_t q = neighbour_offsets_[std::size_t(f)]; q < neighbour_offsets_[std::size_t(f) + 1];
       ++q) {
    normal(neighbours_[q], g);
    m[0] += g[0], m[1] += g[1], m[2] += g[2];
  }
  return n[0] * m[0] + n[1] * m[1] + n[2] * m[2] < 0;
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
    const float d = nx * n0[0] + ny * n0[1] + nz * n0[2];
    if (d >= 0) {
      // Tilted but not turned: the neighbour test of the face and of its neighbours, whose sums
      // read its normal.
      if (!(d * d < tilt_[f] * (nx * nx + ny * ny + nz * nz))) continue;
      const std::int32_t m = face_[f];
      bool fold = folded(P, m);
      for (std::uint32_t q = neighbour_offsets_[std::size_t(m)];
           !fold && q < neighbour_offsets_[std::size_t(m) + 1]; ++q)
        fold = folded(P, neighbours_[q]);
      if (!fold) continue;
    }
    const FapMask by = faps_[f] & active;
    if (by.none()) continue;  // not moved this frame: turned as it was at neutral
    moving |= by;
    any = true;
  }
  return any;
}

}  // namespace fae
