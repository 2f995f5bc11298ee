#include "fae/mesh/mesh_topology.hpp"

#include <algorithm>

namespace fae {

VertexAdjacency vertex_adjacency(const Mesh& mesh) {
  const int nv = static_cast<int>(mesh.V.rows());
  std::vector<std::pair<int, int>> edges;
  edges.reserve(static_cast<std::size_t>(mesh.F.rows()) * 6);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      if (a == b || a < 0 || b < 0 || a >= nv || b >= nv) continue;
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  VertexAdjacency adj;
  adj.offsets.assign(static_cast<std::size_t>(nv) + 1, 0);
  for (auto& e : edges) ++adj.offsets[static_cast<std::size_t>(e.first) + 1];
  for (int v = 0; v < nv; ++v) adj.offsets[v + 1] += adj.offsets[v];
  adj.neighbours.reserve(edges.size());
  for (auto& e : edges) adj.neighbours.push_back(e.second);
  return adj;
}

VertexFaces vertex_faces(const Mesh& mesh) {
  const auto nv = static_cast<std::size_t>(mesh.V.rows());
  VertexFaces vf;
  vf.offsets.assign(nv + 1, 0);
  auto valid = [&](int v) { return v >= 0 && static_cast<std::size_t>(v) < nv; };
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (valid(mesh.F(f, k))) ++vf.offsets[static_cast<std::size_t>(mesh.F(f, k)) + 1];
  for (std::size_t v = 1; v <= nv; ++v) vf.offsets[v] += vf.offsets[v - 1];
  vf.faces.resize(static_cast<std::size_t>(vf.offsets.back()));
  std::vector<int> fill(vf.offsets.begin(), vf.offsets.end() - 1);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (valid(mesh.F(f, k)))
        vf.faces[static_cast<std::size_t>(fill[static_cast<std::size_t>(mesh.F(f, k))]++)] =
            static_cast<int>(f);
  return vf;
}

}  // namespace fae
