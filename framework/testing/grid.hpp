#pragma once
// The tests' flat mesh: a grid of `cells` x `cells` squares, two triangles each, normals +z. Vertex
// (x, y), 0 <= x, y <= cells, is number y (cells + 1) + x, at (x, y) size / cells, jittered by up to
// `jitter` cells in x and y (and 0.05 x that in z); faces (a, a + 1, a + cells + 2) and
// (a, a + cells + 2, a + cells + 1) per cell. grid(n - 1, n - 1) is n x n vertices at unit spacing.
// Header-only: a test that includes it links the mesh library already.
#include <random>

#include "fae/mesh/mesh.hpp"

namespace fae::testing {

inline Mesh grid(int cells, double size = 1, double jitter = 0, unsigned seed = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto j = [&] { return jitter > 0 ? jitter * u(rng) : 0.0; };
  const int n = cells;
  Mesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const double dx = j(), dy = j(), dz = j();
      m.V.row(y * (n + 1) + x) << (x + dx) * size / n, (y + dy) * size / n, 0.05 * dz;
    }
  m.F.resize(2 * n * n, 3);
  int f = 0;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const int a = y * (n + 1) + x, b = a + 1, c = a + n + 1, d = c + 1;
      m.F.row(f++) << a, b, d;
      m.F.row(f++) << a, d, c;
    }
  return m;
}

}  // namespace fae::testing
