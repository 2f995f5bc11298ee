// rbf_kernel plugin wu_c6: Wu's psi_{0,3} (the paper's phi_{3,0} with every sign plus and 101 for 105). C^6
// (first odd power r^7; (1-r)^7 at the edge). Positive definite only in R^1 by construction, and NOT in R^3:
// its 3D Fourier transform is negative from w ~ 14 on, and an 8^3 lattice of spacing 0.2 rho has a negative
// eigenvalue.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) {
  return rbf_plugin::truncated_power_times<7>(r, {5.0, 35.0, 101.0, 147.0, 101.0, 35.0, 5.0});
}

constexpr rbf_plugin::Traits kTraits{"wu",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/false,
                                     /*definiteness_sign=*/0,
                                     /*smoothness=*/6};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(
    wu_c6, "Wu psi_{0,3}: (1-r)^7 (5 + 35r + 101r^2 + 147r^3 + 101r^4 + 35r^5 + 5r^6), C6, not PD in R^3",
    kTraits, phi)
