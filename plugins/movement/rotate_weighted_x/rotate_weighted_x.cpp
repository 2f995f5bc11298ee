// movement plugin rotate_weighted_x: the paper's "weighted X rotation", for the eyelids 19-22.
// Every domain vertex turns about the x-parallel axis through the pivot (the eyeball centre) by
// its own angle, so the lids slide over the eyeball, each vertex keeping its distance from the
// centre. The feature point's y changes by F * IRISD * sign (19/20 close the top lid: down; 21/22
// the bottom lid: up). With q = p_i - pivot in the y-z plane, rho = |q|, alpha = atan2(q.z, q.y)
// and s = +1 in front of the centre (q.z >= 0), -1 behind, the angle that moves a vertex's y by d
// is s * acos((q.y + d) / rho) - alpha (held at the top or bottom of its circle):
// - closing (the lid toward the middle of the eye), vertex i's y changes by w_i * F * IRISD * sign;
// - opening (the lid toward the top or bottom of the ball), vertex i turns by w_i / w_fp times the
//   feature point's angle: skin near the top of its circle would otherwise reach it early and
//   crowd there, its faces turning over.
// Tabulated per vertex (docs/movements.md); stage local.
#include "../movement_plugin.hpp"

namespace fae {
namespace {

constexpr const char* kId = "rotate_weighted_x";

Expected<Rule> make_rule(const MovementInput& in) {
  using namespace movement_plugin;
  if (auto ok = check_domain(kId, in); !ok) return ok.error();
  if (in.fap.axis() != 1 || in.fap.is_rotation())
    return error(kId, in, ErrorCode::invalid_argument,
                 fmt::format("the FAP is not a vertical move (positive motion {}): the weighted x rotation "
                             "turns vertices to move them up or down",
                             to_string(in.fap.positive_motion)));
  auto unit = unit_of(kId, in, in.fap.unit);
  if (!unit) return unit.error();
  auto pivot = finite_pivot(kId, in, in.pivot);
  if (!pivot) return pivot.error();
  *pivot = pivot->cast<float>().cast<double>();  // the rule's own (float) pivot, so that it is exact
  auto fp = needed_point(kId, in, in.fap.feature_point);
  if (!fp) return fp.error();
  auto tab = tabulation(kId, in, 16, 8e-4, 4096);
  if (!tab) return tab.error();

  const std::size_t n = in.domain.size();
  const MatrixX3d& V = in.model.mesh.V;
  struct Circle {
    double qy, qz, rho, alpha, branch, rate;  // rate: y change per FAP unit
  };
  std::vector<Circle> circle(n);
  const double step = *unit * in.fap.sign();
  for (std::size_t i = 0; i < n; ++i) {
    const int v = in.domain[i];
    Circle& c = circle[i];
    c.qy = V(v, 1) - pivot->y();
    c.qz = V(v, 2) - pivot->z();
    c.rho = std::hypot(c.qy, c.qz);
    c.alpha = std::atan2(c.qz, c.qy);
    c.branch = c.qz >= 0 ? 1 : -1;
    c.rate = double(in.weights[i]) * step;
  }
  const double tiny = 1e-12 * (1 + pivot->norm());
  auto theta = [&](const Circle& c, double F) {
    if (c.rho <= tiny) return 0.0;  // on the axis: the rotation cannot move it
    return c.branch * std::acos(std::clamp((c.qy + c.rate * F) / c.rho, -1.0, 1.0)) - c.alpha;
  };
  auto y_of = [](const Circle& c, double angle) { return c.qy * std::cos(angle) - c.qz * std::sin(angle); };

  // The feature point's y is what the FAP specifies: the tolerance applies to it.
  const int fv = in.model.vertex_of(in.fap.feature_point);
  const auto at = std::find(in.domain.begin(), in.domain.end(), fv);
  if (at == in.domain.end())
    return error(kId, in, ErrorCode::invalid_model,
                 fmt::format("feature point {} (vertex {}) is not in the FAP's domain",
                             in.fap.feature_point.str(), fv));
  const Circle& fc = circle[static_cast<std::size_t>(at - in.domain.begin())];
  auto interval_error = [&](double a, double b) {
    const double ta = theta(fc, a), tb = theta(fc, b);
    double worst = 0;
    for (double s : kErrorSamples)
      worst = std::max(worst, std::abs(y_of(fc, ta + s * (tb - ta)) - y_of(fc, theta(fc, a + s * (b - a)))));
    return worst;
  };
  std::vector<double> breaks;
  if (fc.rate != 0) breaks = {(fc.rho - fc.qy) / fc.rate, (-fc.rho - fc.qy) / fc.rate};  // top, bottom
  const std::vector<double> borders = tabulation_borders(*tab, *unit, interval_error, breaks);

  Rule rule = start_rule(in, RuleKind::rotation, RuleStage::local);
  rule.axis = Eigen::Vector3f::UnitX();
  rule.pivot = pivot->cast<float>();
  // Opening: the feature point moves away from the centre's height (up above it, down below it).
  const double fw = in.weights[static_cast<std::size_t>(at - in.domain.begin())];
  auto opening = [&](double F) { return fw > 0 && fc.rate * F * fc.qy > 0; };
  tabulate(rule, borders, n, [&](double F, std::vector<double>& out) {
    if (opening(F)) {
      const double turn = theta(fc, F) / fw;
      for (std::size_t i = 0; i < n; ++i) out[i] = double(in.weights[i]) * turn;
    } else {
      for (std::size_t i = 0; i < n; ++i) out[i] = theta(circle[i], F);
    }
  });
  // Exact while the feature point is between the top and the bottom of its circle.
  if (fc.rate != 0) {
    rule.low = static_cast<float>(std::min(0.0, std::min(breaks[0], breaks[1])));
    rule.high = static_cast<float>(std::max(0.0, std::max(breaks[0], breaks[1])));
  }
  return finished(kId, in, std::move(rule));
}

}  // namespace
}  // namespace fae

FAE_MOVEMENT_PLUGIN(
    rotate_weighted_x,
    "per-vertex rotation about x through the eyeball centre: closing, y moves by w * F * IRISD; "
    "opening, w times the feature point's turn",
    make_rule)
