// rbf_kernel plugin linear: Linear r: C^0 on R^3 (a cone at the origin); -phi is conditionally positive
// definite of order 1, so the system needs a constant term and A is negative definite on {sum w = 0}.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return r; }

constexpr rbf_plugin::Traits kTraits{"polyharmonic",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/0,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/-1,
                                     /*smoothness=*/0};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(linear, "linear r, global, C0, CPD order 1 (sign -)", kTraits, phi)
