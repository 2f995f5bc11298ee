#pragma once
// Vertex adjacency of a mesh in compressed rows: the neighbours of vertex v are
// neighbours[offsets[v] .. offsets[v + 1]); likewise the faces around each vertex.
#include <span>
#include <vector>

#include "fae/mesh/mesh.hpp"

namespace fae {

struct VertexAdjacency {
  std::vector<int> offsets;
  std::vector<int> neighbours;

  std::span<const int> of(int v) const {
    return {neighbours.data() + offsets[v], neighbours.data() + offsets[v + 1]};
  }
};

VertexAdjacency vertex_adjacency(const Mesh& mesh);

struct VertexFaces {
  std::vector<int> offsets;
  std::vector<int> faces;

  std::span<const int> of(int v) const {
    return {faces.data() + offsets[static_cast<std::size_t>(v)],
            faces.data() + offsets[static_cast<std::size_t>(v) + 1]};
  }
};

// The faces around each vertex, in increasing face order.
VertexFaces vertex_faces(const Mesh& mesh);

}  // namespace fae
