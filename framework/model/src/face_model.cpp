#include "fae/model/face_model.hpp"

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <algorithm>

namespace fae {
namespace {

Expected<Eigen::Vector3d> axis_of(const std::string& name) {
  if (name.size() == 2 && (name[0] == '+' || name[0] == '-')) {
    const double s = name[0] == '+' ? 1 : -1;
    switch (name[1]) {
      case 'x': return Eigen::Vector3d(s, 0, 0);
      case 'y': return Eigen::Vector3d(0, s, 0);
      case 'z': return Eigen::Vector3d(0, 0, s);
      default: break;
    }
  }
  return make_error(ErrorCode::invalid_argument,
                    fmt::format("axis '{}': expected one of +x -x +y -y +z -z", name));
}

}  // namespace

Expected<Eigen::Matrix3d> Orientation::rotation() const {
  auto u = axis_of(up), f = axis_of(front);
  if (!u) return u.error().with_context("orientation up");
  if (!f) return f.error().with_context("orientation front");
  if (std::abs(u->dot(*f)) > 0.5)
    return make_error(ErrorCode::invalid_argument,
                      fmt::format("orientation: up '{}' and front '{}' must be different axes", up, front));
  // Rows: the standard x (the face's left), y (up), z (front) in file coordinates.
  const Eigen::Vector3d left = u->cross(*f);
  Eigen::Matrix3d R;
  R.row(0) = left.transpose();
  R.row(1) = u->transpose();
  R.row(2) = f->transpose();
  return R;
}

int FaceModel::vertex_of(FeaturePointId id) const {
  const int slot = feature_point_slot(id);
  return slot < 0 ? -1 : feature_vertex[static_cast<std::size_t>(slot)];
}

bool FaceModel::estimated(FeaturePointId id) const {
  const int slot = feature_point_slot(id);
  return slot >= 0 && feature_vertex[static_cast<std::size_t>(slot)] >= 0 &&
         feature_uncertainty[static_cast<std::size_t>(slot)] >= 0;
}

std::optional<Eigen::Vector3d> FaceModel::feature_point(FeaturePointId id) const {
  const int v = vertex_of(id);
  if (v < 0 || v >= mesh.V.rows()) return std::nullopt;
  return Eigen::Vector3d(mesh.V.row(v).transpose());
}

std::optional<Eigen::Vector3d> FaceModel::eye_opening_centre(bool left) const {
  const FeaturePointId corners[2][2] = {{{3, 8}, {3, 12}}, {{3, 7}, {3, 11}}};
  const FeaturePointId lids[2][4] = {{{3, 2}, {3, 4}, {3, 10}, {3, 14}}, {{3, 1}, {3, 3}, {3, 9}, {3, 13}}};
  auto a = feature_point(corners[left][0]), b = feature_point(corners[left][1]);
  if (!a || !b) return std::nullopt;
  // The corners' midpoint across, the lids' mean height and depth where there are lids.
  Eigen::Vector3d centre = 0.5 * (*a + *b), lid = Eigen::Vector3d::Zero();
  int n = 0;
  for (FeaturePointId id : lids[left])
    if (auto p = feature_point(id)) lid += *p, ++n;
  if (n > 0) centre.tail<2>() = 0.5 * (centre.tail<2>() + lid.tail<2>() / n);
  return centre;
}

Expected<Fapu> FaceModel::fapu() const {
  return measure_fapu([this](FeaturePointId id) -> std::optional<Eigen::Vector3d> {
    auto p = feature_point(id);
    if (!p && id.group == 3 && (id.index == 5 || id.index == 6)) return eye_opening_centre(id.index == 5);
    return p;
  });
}

double body_radius(const Mesh& mesh, const RigidPart& body) {
  if (body.vertices.empty()) return 0;
  std::vector<double> d;
  d.reserve(body.vertices.size());
  for (int v : body.vertices) d.push_back((mesh.V.row(v).transpose() - body.pivot).norm());
  std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
  return d[d.size() / 2];
}

std::vector<Eyeball> eyeballs(const FaceModel& model) {
  std::vector<Eyeball> out;
  for (const RigidPart& b : model.rigid_parts)
    if (b.name == "eye_l" || b.name == "eye_r")
      if (const double r = body_radius(model.mesh, b); r > 0) out.push_back({b.pivot, r});
  return out;
}

bool heads_toward_eye(std::span<const Eyeball> balls, const Eigen::Vector3d& point, int axis,
                      double direction) {
  for (const Eyeball& b : balls)
    if ((point - b.centre).head<2>().norm() < kNearEye * b.radius &&
        (b.centre[axis] - point[axis]) * direction > 0)
      return true;
  return false;
}

const RigidPart* FaceModel::rigid_part(const std::string& name) const {
  for (const auto& r : rigid_parts)
    if (r.name == name) return &r;
  return nullptr;
}

std::vector<int> FaceModel::part_vertices(const std::vector<std::string>& names) const {
  std::vector<char> want(mesh.part_names.size(), 0);
  for (const auto& n : names) {
    const int p = mesh.part_index(n);
    if (p >= 0) want[static_cast<std::size_t>(p)] = 1;
  }
  std::vector<char> in(static_cast<std::size_t>(mesh.V.rows()), 0);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const int p = mesh.face_part.size() ? mesh.face_part[f] : 0;
    if (p >= 0 && static_cast<std::size_t>(p) < want.size() && want[static_cast<std::size_t>(p)])
      for (int k = 0; k < 3; ++k) in[static_cast<std::size_t>(mesh.F(f, k))] = 1;
  }
  std::vector<int> out;
  for (std::size_t v = 0; v < in.size(); ++v)
    if (in[v]) out.push_back(static_cast<int>(v));
  return out;
}

}  // namespace fae
