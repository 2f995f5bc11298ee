// movement plugin tongue_roll: FAP 47, the sides of the tongue roll up into a U. Each vertex
// turns about the axis parallel to z through the pivot (the tongue's midline at the height of
// 6.3 and 6.4) by a signed angle that grows across the tongue: with dx = x_i - pivot.x and the
// half-width W = the distance of 6.3 from the axis,
//   angle entry = sign(dx) * min(1, |dx| / W) * AU
// so the left side (+x) turns up by +angle about +z and the right side up by -angle; the
// midline stays. The profile takes the place of the weights (weighted = 1 multiplies them in
// too). Linear: one interval a side. Stage local.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "tongue_roll";

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  auto au = unit_of(kId, in, FapuKind::au);
  if (!au) return au.error();
  auto pivot = finite_pivot(kId, in, in.pivot);
  if (!pivot) return pivot.error();
  auto side = needed_point(kId, in, {6, 3});
  if (!side) return side.error();
  auto weighted = int_param(kId, in, "weighted", 0, 0, 1);
  if (!weighted) return weighted.error();
  const double half_width = std::hypot(side->x() - pivot->x(), side->y() - pivot->y());
  if (!(half_width > 1e-9 * (1 + pivot->norm())))
    return error(kId, in, ErrorCode::invalid_model,
                 "feature point 6.3 lies on the roll axis (the tongue has no half-width)");

  const MatrixX3d& V = in.model.mesh.V;
  Rule rule = start_rule(in, RuleKind::rotation, RuleStage::local);
  rule.axis = Eigen::Vector3f::UnitZ();
  rule.pivot = pivot->cast<float>();
  linear_table(rule, in.fap.default_range_fapu(), in.domain.size(), [&](std::size_t i, float* t) {
    const double dx = V(in.domain[i], 0) - pivot->x();
    const double s = std::min(1.0, std::abs(dx) / half_width);
    double angle = (dx > 0 ? 1 : dx < 0 ? -1 : 0) * s * *au;
    if (*weighted) angle *= double(in.weights[i]);
    t[0] = static_cast<float>(angle);
  });
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(tongue_roll, "tongue roll: the sides turn up about the midline, the angle growing across",
                    make_rule)
