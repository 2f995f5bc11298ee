// raised_cosine: w = ½ (1 + cos(π d / R)), d the straight-line distance from the feature point,
// R the largest d in the domain (or the parameter `radius`; w = 0 beyond it). Then the common
// falloff exponent and border taper (weighting_support.hpp, docs/weighting.md).
//
// Parameters: falloff (1), taper (0.5), radius (the domain's farthest vertex).
#include <Eigen/Core>
#include <new>

#include "../weighting_support.hpp"

namespace fae {
namespace {

class RaisedCosine final : public Weighting {
 public:
  Expected<void> compute(const WeightingInput& in, std::span<float> weights) const override {
    auto domain = weighting::prepare(in, weights.size(), "raised_cosine");
    if (!domain) return domain.error();
    const weighting::LocalDomain& d = *domain;
    auto shape = weighting::shape_params(d, in.params);
    if (!shape) return shape.error();

    const Mesh& mesh = in.neutral;
    const Eigen::RowVector3d F = mesh.V.row(in.feature_vertex);
    std::vector<double> dist(in.domain.size());
    double farthest = 0;
    for (std::size_t i = 0; i < in.domain.size(); ++i) {
      dist[i] = (mesh.V.row(in.domain[i]) - F).norm();
      farthest = std::max(farthest, dist[i]);
    }
    auto radius = weighting::radius_param(d, in.params, farthest);
    if (!radius) return radius.error();
    for (std::size_t i = 0; i < in.domain.size(); ++i)
      weights[i] = static_cast<float>(weighting::raised_cosine(dist[i], *radius));
    weighting::finish(in, d, *shape, weights);
    return {};
  }
};

Plugin* create() noexcept { return new (std::nothrow) RaisedCosine(); }

constexpr PluginDescriptor kDescriptor{
    kPluginAbi,      PluginKind::weighting,
    "raised_cosine", "raised cosine of the straight-line distance from the feature point",
    "1.0.0",         0,
    &create};

}  // namespace
}  // namespace fae

FAE_PLUGIN(fae::kDescriptor)
