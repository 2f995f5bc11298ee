// rbf_kernel plugin inverse_multiquadric: Inverse multiquadric 1 / sqrt(1 + r^2): C-infinity, positive
// definite in every R^d.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return 1 / std::sqrt(1 + r * r); }

constexpr rbf_plugin::Traits kTraits{"multiquadric",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/-1};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(inverse_multiquadric, "inverse multiquadric 1/sqrt(1 + r^2), global, C-infinity, PD",
                      kTraits, phi)
