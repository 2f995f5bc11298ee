// movement plugin dilate_pupil: FAPs 29/30, pupil dilation. "Growing" is read as the pupil's
// diameter growing by F * IRISD: its radius by m = F * IRISD / 2. About the axis from the
// eyeball centre (pivot) through the pupil centre (the feature point), with the neutral pupil
// radius R_p = IRISD0 / 6 (a third of the iris) and iris radius R_i = IRISD0 / 2, a vertex at
// distance r from the axis moves away from it, tangent to the sphere about the centre through
// it, so that its distance from the axis grows by m * g(r):
//   g = r / R_p inside the pupil, (R_i - r) / (R_i - R_p) across the iris, 0 beyond;
//   d = m * g(r) * (u - (r / h) * a)   (a the axis, u the direction away from it, h the height
//                                        along it; vertices with h <= 0 do not move).
// The profile g takes the place of the weights (weighted = 1 multiplies them in too). Linear:
// one interval a side. Stage local.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "dilate_pupil";

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  auto irisd = unit_of(kId, in, FapuKind::irisd);
  if (!irisd) return irisd.error();
  auto pivot = finite_pivot(kId, in, in.pivot);
  if (!pivot) return pivot.error();
  auto centre = needed_point(kId, in, in.fap.feature_point);
  if (!centre) return centre.error();
  const double irisd0 = *irisd * 1024;
  auto pupil = real_param(kId, in, "pupil_radius", irisd0 / 6, 1e-12, 1e12);
  if (!pupil) return pupil.error();
  auto iris = real_param(kId, in, "iris_radius", irisd0 / 2, 1e-12, 1e12);
  if (!iris) return iris.error();
  if (!(*iris > *pupil))
    return error(kId, in, ErrorCode::out_of_range,
                 fmt::format("iris_radius {} must exceed pupil_radius {}", *iris, *pupil));
  auto weighted = int_param(kId, in, "weighted", 0, 0, 1);
  if (!weighted) return weighted.error();
  const Eigen::Vector3d axis_vector = *centre - *pivot;
  if (!(axis_vector.norm() > 1e-9 * (1 + pivot->norm())))
    return error(kId, in, ErrorCode::invalid_model,
                 fmt::format("the pupil centre {} coincides with the eyeball centre: no pupil axis",
                             in.fap.feature_point.str()));
  const Eigen::Vector3d a = axis_vector.normalized();
  const double Rp = *pupil, Ri = *iris;
  auto g = [&](double r) { return r < Rp ? r / Rp : r < Ri ? (Ri - r) / (Ri - Rp) : 0.0; };

  const double half = *irisd / 2;  // radius growth per FAP unit
  const MatrixX3d& V = in.model.mesh.V;
  Rule rule = start_rule(in, RuleKind::displacement, RuleStage::local);
  linear_table(rule, in.fap.default_range_fapu(), in.domain.size(), [&](std::size_t i, float* t) {
    const Eigen::Vector3d q = V.row(in.domain[i]).transpose() - *pivot;
    const double h = q.dot(a);
    const Eigen::Vector3d radial = q - h * a;
    const double r = radial.norm();
    Eigen::Vector3d d = Eigen::Vector3d::Zero();
    if (h > 0 && r > 1e-12 * (1 + q.norm())) {
      const Eigen::Vector3d u = radial / r;
      d = half * g(r) * (u - (r / h) * a);
      if (*weighted) d *= double(in.weights[i]);
    }
    for (int c = 0; c < 3; ++c) t[c] = static_cast<float>(d[c]);
  });
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(dilate_pupil, "pupil dilation: the pupil's diameter grows by F * IRISD over the eyeball",
                    make_rule)
