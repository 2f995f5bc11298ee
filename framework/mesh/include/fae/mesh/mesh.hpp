#pragma once
// A triangle mesh: V (#V x 3, model units), F (#F x 3, 0-based vertex indices, counter-
// clockwise seen from outside), optional per-vertex UV (#V x 2, wrapping around in u or not) and
// normals (#V x 3), and named parts (each face belongs to one part; part 0 when there are none).
#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

namespace fae {

using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using MatrixX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Mesh {
  MatrixX3d V;
  MatrixX3i F;
  MatrixX2d UV;  // empty, or one row per vertex
  // The texture wraps around in u (a cylindrical projection): u and u + 1 are one place, and a
  // face whose u spans more than one half crosses the seam (crosses_u_seam).
  bool uv_wraps_u = false;
  MatrixX3d N;                          // empty, or one row per vertex
  std::vector<std::string> part_names;  // empty means one unnamed part
  Eigen::VectorXi face_part;            // empty, or one part index per face

  Eigen::Index vertex_count() const { return V.rows(); }
  Eigen::Index face_count() const { return F.rows(); }
  bool has_uv() const { return UV.rows() == V.rows() && V.rows() > 0; }
  bool has_normals() const { return N.rows() == V.rows() && V.rows() > 0; }
  // Index of the part called name, or -1.
  int part_index(const std::string& name) const;
};

// The mesh without the faces of the parts named, and without the vertices only they used (as
// another tool keeps eyeballs, teeth and tongue in meshes of their own). `old_to_new`, when
// given, maps each vertex to its index in the result (-1: removed). UVs, normals and the other
// parts are kept.
Mesh without_parts(const Mesh& mesh, const std::vector<std::string>& parts,
                   std::vector<int>* old_to_new = nullptr);

// A face of texture coordinates u0, u1, u2 on a texture that wraps around in u crosses the seam
// when they span more than one half: it is drawn with its corners of u < 0.5 at u + 1.
inline bool crosses_u_seam(double u0, double u1, double u2) {
  return std::max({u0, u1, u2}) - std::min({u0, u1, u2}) > 0.5;
}

}  // namespace fae
