// movement plugin jaw: FAP 3 open_jaw as a rotation of the jaw about the axis parallel to x
// through the jaw pivot (params pivot_x, pivot_y, pivot_z, else the input's pivot), its angle
// estimated from the linear displacement of 2.1 and the jaw's geometry (the paper's rotation
// "for those FAPs that indirectly imply a rotation"): theta(F) turns 2.1 about the axis so that
// its y drops by exactly F * MNS while its z follows the arc. With q = 2.1 - pivot in the y-z
// plane, rho = |q| and alpha = atan2(q.z, q.y):
//   q.y cos(theta) - q.z sin(theta) = q.y - F * MNS   =>   theta = acos((q.y - F * MNS) / rho) - alpha,
// held at the bottom of 2.1's circle (theta = pi - alpha) for larger F. Negative values close
// the jaw beyond neutral by the mirrored law: 2.1 rises by |F| * MNS along the same arc (theta
// < 0, the same formula), held at the top of the circle. Vertex i turns by w_i * theta(F).
// Tabulated as one angle law times each vertex's weight (a separable rule, docs/movements.md);
// exact range [-reach_up, reach]; stage rigid_parts.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "jaw";

Expected<Eigen::Vector3d> jaw_pivot(const MovementInput& in) {
  using namespace movement_plugin;
  const char* keys[] = {"pivot_x", "pivot_y", "pivot_z"};
  int given = 0;
  for (const char* k : keys) given += in.params.count(k) ? 1 : 0;
  if (given == 0) return finite_pivot(kId, in, in.pivot);
  Eigen::Vector3d p;
  for (int c = 0; c < 3; ++c) {
    if (!in.params.count(keys[c]))
      return error(
          kId, in, ErrorCode::invalid_argument,
          fmt::format("parameter {} is missing (the jaw pivot needs pivot_x, pivot_y and pivot_z)", keys[c]));
    p[c] = in.params.find(keys[c])->second;
  }
  return finite_pivot(kId, in, p);
}

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  auto mns = unit_of(kId, in, FapuKind::mns);
  if (!mns) return mns.error();
  auto pivot = jaw_pivot(in);
  if (!pivot) return pivot.error();
  *pivot = pivot->cast<float>().cast<double>();  // the rule's own (float) pivot, so that it is exact
  auto chin = needed_point(kId, in, {2, 1});
  if (!chin) return chin.error();
  auto tab = tabulation(kId, in, 16, 8e-4, 4096);
  if (!tab) return tab.error();

  const double qy = chin->y() - pivot->y(), qz = chin->z() - pivot->z();
  const double rho = std::hypot(qy, qz);
  if (!(qz > 1e-6 * std::max(rho, 1.0)))
    return error(kId, in, ErrorCode::invalid_model,
                 fmt::format("2.1 (z = {}) is not in front of the jaw pivot (z = {}): opening the jaw "
                             "would not lower it",
                             chin->z(), pivot->z()));
  const double alpha = std::atan2(qz, qy);
  // 2.1 reaches the bottom of its circle at F = reach, the top at F = -reach_up.
  const double reach = (qy + rho) / *mns, reach_up = (rho - qy) / *mns;
  auto theta = [&](double F) { return std::acos(std::clamp((qy - F * *mns) / rho, -1.0, 1.0)) - alpha; };
  auto chin_y = [&](double angle) { return qy * std::cos(angle) - qz * std::sin(angle); };
  // Error of 2.1's y when theta is interpolated linearly between a and b.
  auto interval_error = [&](double a, double b) {
    const double ta = theta(a), tb = theta(b);
    double worst = 0;
    for (double s : kErrorSamples) {
      const double F = a + s * (b - a);
      worst = std::max(worst, std::abs(chin_y(ta + s * (tb - ta)) - chin_y(theta(F))));
    }
    return worst;
  };
  const std::vector<double> borders = tabulation_borders(*tab, *mns, interval_error, {reach, -reach_up});

  Rule rule = start_rule(in, RuleKind::rotation, RuleStage::rigid_parts);
  rule.axis = Eigen::Vector3f::UnitX();
  rule.pivot = pivot->cast<float>();
  // Separable: vertex i turns by w_i x theta(F). Exact between 2.1 at the top and at the
  // bottom of its circle; held beyond.
  tabulate_separable(rule, borders, std::vector<float>(in.weights.begin(), in.weights.end()), theta);
  rule.low = static_cast<float>(-reach_up);
  rule.high = static_cast<float>(reach);
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(jaw, "jaw rotation about x through the jaw pivot; 2.1 drops by F * MNS", make_rule)
