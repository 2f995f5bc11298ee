#pragma once
// The rules tests' mesh: an n x n grid near the plane z = 0 (spacing 1/n), its points jittered by
// up to `jitter` cells (and 0.05 x that in z), two triangles a cell, normals +z.
#include <random>

#include "fae/mesh/mesh.hpp"

namespace fae::testing {

inline Mesh grid(int n, double jitter = 0, unsigned seed = 0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  auto j = [&] { return jitter > 0 ? jitter * u(rng) : 0.0; };
  Mesh m;
  m.V.resize((n + 1) * (n + 1), 3);
  for (int y = 0; y <= n; ++y)
    for (int x = 0; x <= n; ++x) {
      const double dx = j(), dy = j(), dz = j();
      m.V.row(y * (n + 1) + x) << (x + dx) / n, (y + dy) / n, 0.05 * dz;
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
