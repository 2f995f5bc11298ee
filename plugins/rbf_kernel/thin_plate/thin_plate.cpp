// rbf_kernel plugin thin_plate: Thin-plate spline r^2 log r (0 at r = 0): C^1 on R^3 (phi'' ~ 2 log r at 0);
// conditionally positive definite of order 2, so the system needs a linear term and A is positive definite on
// {P^T w = 0}. The shape scale only adds a multiple of r^2, which those w cancel.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return r > 0 ? r * r * std::log(r) : 0.0; }

constexpr rbf_plugin::Traits kTraits{"polyharmonic",
                                     /*compact=*/false,
                                     /*polynomial_degree=*/1,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/1};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(thin_plate, "thin-plate spline r^2 log r, global, C1, CPD order 2 (sign +)", kTraits,
                      phi)
