// rbf_kernel plugin paper_phi32: phi_{3,2} exactly as printed in the FAE paper. The paper says C^2; phi'(0) =
// -80: C^0. It is negative on about 0.283 < r < 1, its integral over R^3 is negative, and it is NOT positive
// definite: the interpolation matrix of a 23^3 lattice of spacing 0.1 rho has 1^T A 1 < 0.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<5>(r, {8.0, -40.0, 48.0, -25.0, 5.0}); }

constexpr rbf_plugin::Traits kTraits{"published",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/0,
                                     /*smoothness=*/0};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(paper_phi32,
                      "phi_{3,2} as published: (1-r)^5 (8 - 40r + 48r^2 - 25r^3 + 5r^4), C0, not PD", kTraits,
                      phi)
