#include "fae/mesh/mesh.hpp"

namespace fae {

int Mesh::part_index(const std::string& name) const {
  for (std::size_t i = 0; i < part_names.size(); ++i)
    if (part_names[i] == name) return static_cast<int>(i);
  return -1;
}

Mesh without_parts(const Mesh& mesh, const std::vector<std::string>& parts, std::vector<int>* old_to_new) {
  std::vector<char> gone_part(mesh.part_names.size(), 0);
  for (const std::string& name : parts)
    if (const int p = mesh.part_index(name); p >= 0) gone_part[static_cast<std::size_t>(p)] = 1;
  auto kept = [&](Eigen::Index f) {
    if (mesh.face_part.size() != mesh.F.rows()) return true;
    const int p = mesh.face_part[f];
    return p < 0 || static_cast<std::size_t>(p) >= gone_part.size() ||
           !gone_part[static_cast<std::size_t>(p)];
  };
  std::vector<int> map(static_cast<std::size_t>(mesh.V.rows()), -1);
  int nv = 0;
  Eigen::Index nf = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    if (kept(f)) {
      ++nf;
      for (int k = 0; k < 3; ++k)
        if (int& v = map[static_cast<std::size_t>(mesh.F(f, k))]; v < 0) v = nv++;
    }
  Mesh out;
  out.V.resize(nv, 3);
  out.F.resize(nf, 3);
  out.uv_wraps_u = mesh.uv_wraps_u;
  if (mesh.has_uv()) out.UV.resize(nv, 2);
  if (mesh.has_normals()) out.N.resize(nv, 3);
  for (std::size_t v = 0; v < map.size(); ++v) {
    if (map[v] < 0) continue;
    out.V.row(map[v]) = mesh.V.row(Eigen::Index(v));
    if (mesh.has_uv()) out.UV.row(map[v]) = mesh.UV.row(Eigen::Index(v));
    if (mesh.has_normals()) out.N.row(map[v]) = mesh.N.row(Eigen::Index(v));
  }
  out.part_names = mesh.part_names;
  if (mesh.face_part.size() == mesh.F.rows()) out.face_part.resize(nf);
  for (Eigen::Index f = 0, g = 0; f < mesh.F.rows(); ++f) {
    if (!kept(f)) continue;
    for (int k = 0; k < 3; ++k) out.F(g, k) = map[static_cast<std::size_t>(mesh.F(f, k))];
    if (out.face_part.size()) out.face_part[g] = mesh.face_part[f];
    ++g;
  }
  if (old_to_new) *old_to_new = std::move(map);
  return out;
}

}  // namespace fae
