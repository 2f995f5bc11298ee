#pragma once
// Distances along a mesh's surface from one vertex (fast marching on the triangles, with edge
// updates where a triangle is obtuse), stopping at `limit`; vertices not reached, or for
// which `allowed` is false, stay at +infinity.
#include <functional>
#include <vector>

#include "fae/mesh/mesh.hpp"
#include "fae/mesh/mesh_topology.hpp"

namespace fae {

std::vector<double> geodesic_distances(const Mesh& mesh, const VertexFaces& incidence, int source,
                                       double limit, const std::function<bool(int)>& allowed = {});

}  // namespace fae
