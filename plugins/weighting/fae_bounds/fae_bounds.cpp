// fae_bounds: the weights of the FAE paper (Lavagetto and Pockaj, section 3.1.1, Figure 10), read
// as the product of two piecewise-linear hats in the face plane (docs/weighting.md):
//
//   W = Wx * Wy,   Wx = (P.x - Xmin.x) / (F.x - Xmin.x)  for P.x <= F.x,
//                  Wx = (Xmax.x - P.x) / (Xmax.x - F.x)  for P.x >  F.x,   clamped to [0, 1],
//
// and Wy likewise with Ymin and Ymax. P is the vertex, F the feature point; Xmin is the bounding
// vertex with the largest x below F.x, Xmax the one with the smallest x above, and so on; a side
// with no bounding vertex ends at the domain's farthest vertex on that side. Then the common
// falloff exponent and border taper (weighting_support.hpp).
//
// Parameters: falloff (1), taper (0.5), bounds_by_axis (1: a bounding vertex limits only the axis
// along which it lies farther from F; 0: it limits both), flat_side (0.1: a side of a hat narrower
// than this fraction of the hat's wider side is flat, W = 1 on it, for a feature point at the
// domain's edge).
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <new>

#include "../weighting_support.hpp"

namespace fae {
namespace {

// One axis' hat: its ends and which sides are flat.
struct Hat {
  double lo = 0, centre = 0, hi = 0;
  bool flat_lo = false, flat_hi = false;

  double operator()(double p) const {
    if (p <= centre) return flat_lo ? 1.0 : std::clamp((p - lo) / (centre - lo), 0.0, 1.0);
    return flat_hi ? 1.0 : std::clamp((hi - p) / (hi - centre), 0.0, 1.0);
  }
};

class FaeBounds final : public Weighting {
 public:
  Expected<void> compute(const WeightingInput& in, std::span<float> weights) const override {
    auto domain = weighting::prepare(in, weights.size(), "fae_bounds");
    if (!domain) return domain.error();
    const weighting::LocalDomain& d = *domain;
    auto shape = weighting::shape_params(d, in.params);
    if (!shape) return shape.error();
    auto by_axis = weighting::checked_param(d, in.params, "bounds_by_axis", 1.0, 0.0, 1.0, false);
    if (!by_axis) return by_axis.error();
    if (*by_axis != 0.0 && *by_axis != 1.0)
      return make_error(ErrorCode::out_of_range,
                        fmt::format("{}: parameter bounds_by_axis = {}: expected 0 or 1", d.where, *by_axis));
    auto flat_side = weighting::checked_param(d, in.params, "flat_side", 0.1, 0.0, 1.0, false);
    if (!flat_side) return flat_side.error();

    const Mesh& mesh = in.neutral;
    const Eigen::Vector3d F = mesh.V.row(in.feature_vertex).transpose();
    // The domain's extent in x and y.
    Eigen::Array2d lo = F.head<2>(), hi = F.head<2>();
    for (int v : in.domain) {
      lo = lo.min(Eigen::Array2d(mesh.V(v, 0), mesh.V(v, 1)));
      hi = hi.max(Eigen::Array2d(mesh.V(v, 0), mesh.V(v, 1)));
    }
    std::array<Hat, 2> hats;
    for (int axis = 0; axis < 2; ++axis) {
      Hat& h = hats[static_cast<std::size_t>(axis)];
      h.centre = F[axis];
      h.lo = -weighting::kInfinity;
      h.hi = weighting::kInfinity;
      for (int b : in.bounds) {
        const Eigen::Vector2d off(mesh.V(b, 0) - F.x(), mesh.V(b, 1) - F.y());
        const int along = std::abs(off.x()) >= std::abs(off.y()) ? 0 : 1;
        if (*by_axis == 1.0 && along != axis) continue;
        const double p = mesh.V(b, axis);
        if (p < h.centre) h.lo = std::max(h.lo, p);
        if (p > h.centre) h.hi = std::min(h.hi, p);
      }
      if (h.lo == -weighting::kInfinity) h.lo = lo[axis];
      if (h.hi == weighting::kInfinity) h.hi = hi[axis];
      const double below = h.centre - h.lo, above = h.hi - h.centre, wider = std::max(below, above);
      h.flat_lo = !(below > 0) || below < *flat_side * wider;
      h.flat_hi = !(above > 0) || above < *flat_side * wider;
    }
    for (std::size_t i = 0; i < in.domain.size(); ++i) {
      const int v = in.domain[i];
      weights[i] = static_cast<float>(hats[0](mesh.V(v, 0)) * hats[1](mesh.V(v, 1)));
    }
    weighting::finish(in, d, *shape, weights);
    return {};
  }
};

Plugin* create() noexcept { return new (std::nothrow) FaeBounds(); }

constexpr PluginDescriptor kDescriptor{
    kPluginAbi,   PluginKind::weighting,
    "fae_bounds", "the FAE paper's weights: hats in x and y between the bounding points",
    "1.0.0",      0,
    &create};

}  // namespace
}  // namespace fae

FAE_PLUGIN(fae::kDescriptor)
