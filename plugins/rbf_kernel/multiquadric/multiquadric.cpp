// rbf_kernel plugin multiquadric: Hardy's multiquadric sqrt(1 + r^2): C-infinity; -phi is conditionally
// positive definite of order 1, so the system needs a constant term and A is negative definite on {sum w =
// 0}.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return std::sqrt(1 + r * r); }

constexpr rbf_plugin::Traits kTraits{"multiquadric",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/0,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/-1,
                                     /*smoothness=*/-1};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(multiquadric, "multiquadric sqrt(1 + r^2), global, C-infinity, CPD order 1 (sign -)",
                      kTraits, phi)
