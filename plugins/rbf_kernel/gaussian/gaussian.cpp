// rbf_kernel plugin gaussian: Gaussian exp(-r^2), r = distance / shape scale: C-infinity, positive definite
// in every R^d.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return std::exp(-r * r); }

constexpr rbf_plugin::Traits kTraits{"gaussian",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/-1};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(gaussian, "Gaussian exp(-r^2), global, C-infinity, PD", kTraits, phi)
