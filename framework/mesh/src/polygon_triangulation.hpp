#pragma once
// Internal: splits a polygon of any size into triangles that keep its winding, for the mesh
// readers. A convex quad is split along its shorter diagonal (a tie from its first corner), any
// other convex polygon fanned from its first corner; a concave one is ear-clipped in
// its best-fit (Newell) plane.
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

namespace fae::detail {

// Appends points.size() - 2 triangles of corner positions (0 .. points.size() - 1) to out.
// Returns false when the polygon is not simple (no ear left to clip), or is concave with more
// than 4096 corners: the rest is then fanned. A polygon of zero area is fanned (its triangles
// are degenerate; the mesh checks report them).
bool triangulate_polygon(std::span<const Eigen::Vector3d> points, std::vector<std::array<int, 3>>& out);

}  // namespace fae::detail
