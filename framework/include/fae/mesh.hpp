#pragma once
// A triangle mesh: V (#V x 3, model units), F (#F x 3, 0-based vertex indices, counter-
// clockwise seen from outside), optional per-vertex UV (#V x 2) and normals (#V x 3), and
// named parts (each face belongs to one part; part 0 when there are none).
#include <Eigen/Core>
#include <string>
#include <vector>

namespace fae {

using MatrixX3d = Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor>;
using MatrixX2d = Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor>;
using MatrixX3i = Eigen::Matrix<int, Eigen::Dynamic, 3, Eigen::RowMajor>;

struct Mesh {
  MatrixX3d V;
  MatrixX3i F;
  MatrixX2d UV;                         // empty, or one row per vertex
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

}  // namespace fae
