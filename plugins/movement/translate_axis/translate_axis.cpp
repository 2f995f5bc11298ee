// movement plugin translate_axis: translation parallel to X, Y or Z (the paper's first
// pre-defined movement). Vertex i of the domain moves by w_i * F * FAPU along the FAP's axis,
// in the direction of its positive motion: entry = w_i * unit * sign * e_axis. Linear: one
// interval a side. Stage local.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "translate_axis";

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  const int axis = in.fap.axis();
  if (axis < 0 || in.fap.is_rotation())
    return error(kId, in, ErrorCode::invalid_argument,
                 fmt::format("the FAP has no translation axis (its positive motion is {})",
                             to_string(in.fap.positive_motion)));
  auto unit = unit_of(kId, in, in.fap.unit);
  if (!unit) return unit.error();
  const Eigen::Vector3d step = *unit * in.fap.sign() * unit_axis(axis);

  Rule rule = start_rule(in, RuleKind::displacement, RuleStage::local);
  linear_table(rule, in.fap.default_range_fapu(), in.domain.size(), [&](std::size_t i, float* t) {
    const Eigen::Vector3d d = double(in.weights[i]) * step;
    for (int c = 0; c < 3; ++c) t[c] = static_cast<float>(d[c]);
  });
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(translate_axis, "translation parallel to the FAP's axis: w * F * FAPU", make_rule)
