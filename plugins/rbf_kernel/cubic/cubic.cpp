// rbf_kernel plugin cubic: Cubic r^3: C^2 on R^3 (phi'''(0) = 6); conditionally positive definite of order 2,
// so the system needs a linear term and A is positive definite on {P^T w = 0}.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return r * r * r; }

constexpr rbf_plugin::Traits kTraits{"polyharmonic",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/1,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/2};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(cubic, "cubic r^3, global, C2, CPD order 2 (sign +)", kTraits, phi)
