#include "fae/mesh/geodesic.hpp"

#include <cmath>
#include <limits>
#include <numeric>
#include <queue>

namespace fae {

namespace {

// Fast-marching update of c from a and b (Kimmel and Sethian 1998).
double triangle_update(const Eigen::Vector3d& C, const Eigen::Vector3d& A, double TA,
                       const Eigen::Vector3d& B, double TB) {
  if (TA > TB) return triangle_update(C, B, TB, A, TA);
  const double a = (B - C).norm(), b = (A - C).norm();
  const double edge = std::min(b + TA, a + TB);
  if (a <= 0 || b <= 0) return edge;
  const double cos_t = (A - C).dot(B - C) / (a * b);
  if (cos_t < 0) return edge;  // obtuse at C: edge updates only
  const double sin2 = std::max(0.0, 1 - cos_t * cos_t);
  const double u = TB - TA;
  const double qa = a * a + b * b - 2 * a * b * cos_t;
  const double qb = 2 * b * u * (a * cos_t - b);
  const double qc = b * b * (u * u - a * a * sin2);
  const double disc = qb * qb - 4 * qa * qc;
  if (qa <= 0 || disc < 0) return edge;
  const double t = (-qb + std::sqrt(disc)) / (2 * qa);
  if (u < t) {
    const double r = b * (t - u) / t;
    if (a * cos_t < r && r < a / cos_t) return std::min(edge, TA + t);
  }
  return edge;
}

}  // namespace

std::vector<double> geodesic_distances(const Mesh& mesh, const VertexFaces& incidence, int source,
                                       double limit, const std::function<bool(int)>& allowed) {
  const double inf = std::numeric_limits<double>::infinity();
  const auto nv = static_cast<std::size_t>(mesh.V.rows());
  std::vector<double> T(nv, inf);
  std::vector<char> done(nv, 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  T[static_cast<std::size_t>(source)] = 0;
  heap.push({0.0, source});
  auto P = [&](int v) -> Eigen::Vector3d { return mesh.V.row(v).transpose(); };
  while (!heap.empty()) {
    auto [d, v] = heap.top();
    heap.pop();
    const auto vs = static_cast<std::size_t>(v);
    if (done[vs] || d > T[vs]) continue;
    done[vs] = 1;
    if (d > limit) break;
    for (int k = incidence.offsets[vs]; k < incidence.offsets[vs + 1]; ++k) {
      const int f = incidence.faces[static_cast<std::size_t>(k)];
      for (int e = 0; e < 3; ++e) {
        const int c = mesh.F(f, e);
        const auto cs = static_cast<std::size_t>(c);
        if (done[cs] || (allowed && !allowed(c))) continue;
        // The triangle's other vertex: a full update when it is known, else an edge update.
        int other = -1;
        for (int q = 0; q < 3; ++q)
          if (mesh.F(f, q) != c && mesh.F(f, q) != v) other = mesh.F(f, q);
        double t = T[vs] + (P(c) - P(v)).norm();
        if (other >= 0 && done[static_cast<std::size_t>(other)])
          t = std::min(t, triangle_update(P(c), P(v), T[vs], P(other), T[static_cast<std::size_t>(other)]));
        if (t < T[cs]) {
          T[cs] = t;
          heap.push({t, c});
        }
      }
    }
  }
  for (std::size_t v = 0; v < nv; ++v)
    if (T[v] > limit) T[v] = inf;
  return T;
}

}  // namespace fae
