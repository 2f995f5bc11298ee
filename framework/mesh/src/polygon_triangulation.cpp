#include "polygon_triangulation.hpp"

#include <Eigen/Geometry>

namespace fae::detail {
namespace {

// Ear clipping costs up to n^3; a concave polygon with more corners than this is fanned
// (and reported as not simple) rather than let a hostile file stall the reader.
constexpr int kMaxClippedCorners = 4096;

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// p inside triangle abc (counterclockwise) or on its edges.
bool inside(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
            const Eigen::Vector2d& c) {
  return cross2(a, b, p) >= 0 && cross2(b, c, p) >= 0 && cross2(c, a, p) >= 0;
}

void fan(int first, const std::vector<int>& ring, std::vector<std::array<int, 3>>& out) {
  for (std::size_t i = static_cast<std::size_t>(first) + 1; i + 1 < ring.size(); ++i)
    out.push_back({ring[static_cast<std::size_t>(first)], ring[i], ring[i + 1]});
}

}  // namespace

bool triangulate_polygon(std::span<const Eigen::Vector3d> points, std::vector<std::array<int, 3>>& out) {
  const int n = static_cast<int>(points.size());
  if (n < 3) return true;
  if (n == 3) {
    out.push_back({0, 1, 2});
    return true;
  }
  std::vector<int> ring(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) ring[i] = i;
  // Newell's normal: robust for non-planar polygons, its length is twice the projected area.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = points[i];
    const Eigen::Vector3d& q = points[(i + 1) % n];
    normal += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                              (p.x() - q.x()) * (p.y() + q.y()));
  }
  const double len = normal.norm();
  if (!(len > 0)) {
    fan(0, ring, out);
    return true;
  }
  normal /= len;
  const Eigen::Vector3d u = normal.unitOrthogonal();
  const Eigen::Vector3d v = normal.cross(u);  // u x v = normal: counterclockwise stays so in 2D
  std::vector<Eigen::Vector2d> q(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) q[i] = {points[i].dot(u), points[i].dot(v)};

  bool convex = true;
  for (int i = 0; i < n && convex; ++i)
    if (cross2(q[(i + n - 1) % n], q[i], q[(i + 1) % n]) < 0) convex = false;
  if (convex) {
    // A quad is split along its shorter diagonal (the better-shaped pair of triangles, and the
    // same split on both sides of a mirror-symmetric mesh, whatever its corners' order); a tie
    // or a longer polygon is fanned from its first corner.
    if (n == 4 &&
        (points[1] - points[3]).squaredNorm() < (points[0] - points[2]).squaredNorm() * (1 - 1e-9)) {
      out.push_back({0, 1, 3});
      out.push_back({1, 2, 3});
      return true;
    }
    fan(0, ring, out);
    return true;
  }

  // Ear clipping over the remaining ring, each search starting where the last ear was cut.
  if (n > kMaxClippedCorners) {
    fan(0, ring, out);
    return false;
  }
  std::size_t from = 0;
  while (ring.size() > 3) {
    const std::size_t m = ring.size();
    bool clipped = false;
    for (std::size_t step = 0; step < m && !clipped; ++step) {
      const std::size_t i = (from + step) % m;
      const int a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
      if (cross2(q[a], q[b], q[c]) <= 0) continue;  // reflex or flat corner
      bool empty = true;
      for (std::size_t j = 0; j < m && empty; ++j) {
        const int p = ring[j];
        if (p == a || p == b || p == c) continue;
        if (q[p] == q[a] || q[p] == q[b] || q[p] == q[c]) continue;
        if (inside(q[p], q[a], q[b], q[c])) empty = false;
      }
      if (!empty) continue;
      out.push_back({a, b, c});
      ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
      from = i == 0 ? 0 : i - 1;
      clipped = true;
    }
    if (!clipped) {
      fan(0, ring, out);
      return false;
    }
  }
  out.push_back({ring[0], ring[1], ring[2]});
  return true;
}

}  // namespace fae::detail
