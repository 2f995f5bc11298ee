// The contacts on a stream (lip and eyeball contact) as morph targets of that stream
// (fae/rig/rig.hpp, docs/rig.md).
#include <fmt/format.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "fae/animation/animator.hpp"
#include "fae/rig/rig.hpp"

namespace fae {

RigStreamTargets contact_targets(const Rig& rig, const Mesh& neutral, const RuleSet& rules,
                                 std::span<const FapValues> values) {
  RigStreamTargets out;
  if (values.empty()) return out;
  const EyeballContact eyeballs = make_eyeball_contact(neutral, rules.rules);
  std::vector<std::uint32_t> vertices;  // the vertices the contacts can move, increasing
  for (const LipContact::Follower& f : rules.lip_contact.followers)
    vertices.push_back(static_cast<std::uint32_t>(f.vertex));
  for (const EyeballContact::Lid& lid : eyeballs.lids)
    vertices.push_back(static_cast<std::uint32_t>(lid.vertex));
  if (vertices.empty()) return out;
  std::sort(vertices.begin(), vertices.end());
  vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
  const std::size_t m = vertices.size(), frames = values.size(), J = rig.joints.size();

  RuleSet without = rules;
  without.lip_contact = {};
  AnimatorOptions no_eyeballs;
  no_eyeballs.eyeball_contact = false;
  const Animator with_contact(neutral, rules), no_contact(neutral, without, no_eyeballs);
  const std::size_t nv = with_contact.vertex_count();
  std::vector<float> a(3 * nv), b(3 * nv), weights(rig.targets.size());
  std::vector<Eigen::Quaternionf> local(J);
  std::vector<Eigen::Matrix3d> global(J);

  // Per frame with a correction: the correction in the rest pose, 3 per vertex.
  std::vector<std::size_t> at;  // the frames
  std::vector<Eigen::VectorXd> rows;
  for (std::size_t f = 0; f < frames; ++f) {
    // The values as the animator ran them, posed as they are (adjusting them again could move
    // them: joint limits are not idempotent on values the fold guard has scaled).
    with_contact.pose(values[f], a);
    no_contact.pose(values[f], b);
    Eigen::VectorXd row = Eigen::VectorXd::Zero(Eigen::Index(3 * m));
    bool any = false;
    for (std::size_t i = 0; i < m; ++i)
      for (std::size_t c = 0; c < 3; ++c) {
        const double d = double(a[3 * vertices[i] + c]) - double(b[3 * vertices[i] + c]);
        row[Eigen::Index(3 * i + c)] = d;
        any = any || d != 0;
      }
    if (!any) continue;
    // Skinning turns a rest-pose offset by L = sum of w_j times joint j's rotation (its own and its
    // parents'); the offset that skinning turns into the correction is L^-1 times it.
    rig.pose(values[f], weights, local);
    for (std::size_t j = 0; j < J; ++j) {
      const Eigen::Matrix3d R = local[j].cast<double>().normalized().toRotationMatrix();
      global[j] = rig.joints[j].parent >= 0 ? global[std::size_t(rig.joints[j].parent)] * R : R;
    }
    for (std::size_t i = 0; i < m && J > 1; ++i) {
      Eigen::Matrix3d L = Eigen::Matrix3d::Zero();
      for (std::size_t k = 0; k < 4; ++k)
        L += double(rig.skin_weights[vertices[i]][k]) * global[rig.skin_joints[vertices[i]][k]];
      auto d = row.segment<3>(Eigen::Index(3 * i));
      d = L.partialPivLu().solve(Eigen::Vector3d(d));
    }
    for (std::size_t i = 0; i < m; ++i)
      out.largest_correction = std::max(out.largest_correction, row.segment<3>(Eigen::Index(3 * i)).norm());
    at.push_back(f);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return out;

  // Gram-Schmidt over the frames, the frame whose correction is farthest from the span so far
  // first, until every vertex of every frame is within the tolerance.
  const double tol = std::max(double(rig.tolerance), 1e-12);
  auto farthest = [&](const Eigen::VectorXd& r) {
    double worst = 0;
    for (std::size_t i = 0; i < m; ++i)
      worst = std::max(worst, r.segment<3>(Eigen::Index(3 * i)).squaredNorm());
    return std::sqrt(worst);
  };
  std::vector<Eigen::VectorXd> residual = rows, basis;
  for (;;) {
    std::size_t pick = 0;
    double worst = 0;
    for (std::size_t r = 0; r < residual.size(); ++r)
      if (const double w = farthest(residual[r]); w > worst) worst = w, pick = r;
    if (worst <= tol / 2 || basis.size() == rows.size()) break;
    Eigen::VectorXd e = residual[pick];
    for (const Eigen::VectorXd& q : basis) e -= q.dot(e) * q;  // again, against rounding
    const double norm = e.norm();
    if (!(norm > 0)) break;
    e /= norm;
    for (Eigen::VectorXd& r : residual) r -= e.dot(r) * e;
    basis.push_back(std::move(e));
  }

  // Each basis vector a target over the vertices it moves, scaled so that its weights lie in
  // [-1, 1]; the weights are the frames' coordinates.
  const std::size_t K = basis.size();
  Eigen::MatrixXd coord(Eigen::Index(rows.size()), Eigen::Index(K));
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t k = 0; k < K; ++k) coord(Eigen::Index(r), Eigen::Index(k)) = basis[k].dot(rows[r]);
  out.weights.assign(frames * K, 0.0f);
  for (std::size_t k = 0; k < K; ++k) {
    const double scale = std::max(coord.col(Eigen::Index(k)).cwiseAbs().maxCoeff(), 1e-300);
    RigTarget t;
    t.name = fmt::format("contact_{}", k + 1);
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector3d d = scale * basis[k].segment<3>(Eigen::Index(3 * i));
      if (d.squaredNorm() == 0) continue;
      t.vertices.push_back(vertices[i]);
      for (int c = 0; c < 3; ++c) t.delta.push_back(static_cast<float>(d[c]));
    }
    for (std::size_t r = 0; r < rows.size(); ++r)
      out.weights[at[r] * K + k] = static_cast<float>(coord(Eigen::Index(r), Eigen::Index(k)) / scale);
    out.targets.push_back(std::move(t));
  }

  // What the file will hold (floats) against the corrections.
  for (std::size_t r = 0; r < rows.size(); ++r) {
    Eigen::VectorXd got = Eigen::VectorXd::Zero(Eigen::Index(3 * m));
    for (std::size_t k = 0; k < K; ++k) {
      const RigTarget& t = out.targets[k];
      const double w = out.weights[at[r] * K + k];
      for (std::size_t i = 0, j = 0; i < t.vertices.size(); ++i) {
        while (vertices[j] != t.vertices[i]) ++j;
        for (std::size_t c = 0; c < 3; ++c) got[Eigen::Index(3 * j + c)] += w * double(t.delta[3 * i + c]);
      }
    }
    out.largest_error = std::max(out.largest_error, farthest(rows[r] - got));
  }
  return out;
}

}  // namespace fae
