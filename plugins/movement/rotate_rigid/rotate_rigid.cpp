// movement plugin rotate_rigid: proper rotation about an axis parallel to X, Y or Z through the
// pivot (the paper's third pre-defined movement): the eyeballs (23-26, about the eyeball
// centre) and the head (48-50, about 7.1). Vertex i turns by w_i * F * AU about the FAP's
// axis (+x pitch, +y yaw, +z roll): angle entry = w_i * 1e-5 rad per unit. Linear: one
// interval a side. Stage head for the head's FAPs (feature-point group 7), rigid_parts else.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "rotate_rigid";

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  const int axis = in.fap.axis();
  if (!in.fap.is_rotation() || axis < 0)
    return error(kId, in, ErrorCode::invalid_argument,
                 fmt::format("the FAP is not a rotation about an axis (unit {}, positive motion {})",
                             to_string(in.fap.unit), to_string(in.fap.positive_motion)));
  auto unit = unit_of(kId, in, in.fap.unit);
  if (!unit) return unit.error();
  auto pivot = finite_pivot(kId, in, in.pivot);
  if (!pivot) return pivot.error();

  const RuleStage stage = in.fap.fdp_group == 7 ? RuleStage::head : RuleStage::rigid_parts;
  Rule rule = start_rule(in, RuleKind::rotation, stage);
  rule.axis = unit_axis(axis).cast<float>();
  rule.pivot = pivot->cast<float>();
  const double per_unit = *unit * in.fap.sign();
  linear_table(rule, in.fap.default_range_fapu(), in.domain.size(),
               [&](std::size_t i, float* t) { t[0] = static_cast<float>(double(in.weights[i]) * per_unit); });
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(rotate_rigid, "rotation about the FAP's axis through the pivot: w * F * AU", make_rule)
