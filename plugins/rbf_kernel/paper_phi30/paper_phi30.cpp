// rbf_kernel plugin paper_phi30: phi_{3,0} exactly as printed in the FAE paper (section 3.2.1), signs and
// all. The paper says C^6; phi'(0) = -70, so phi(|x|) has a cone point at the origin: C^0. It is negative on
// about 0.83 < r < 1 (tiny: > -2e-7). Its Fourier transform on R^3 tested positive (docs/rbf-kernels.md).
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) {
  return rbf_plugin::truncated_power_times<7>(r, {5.0, -35.0, 105.0, -147.0, 101.0, -35.0, 5.0});
}

constexpr rbf_plugin::Traits kTraits{"published",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/0};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(
    paper_phi30,
    "phi_{3,0} as published: (1-r)^7 (5 - 35r + 105r^2 - 147r^3 + 101r^4 - 35r^5 + 5r^6), C0, PD (tested)",
    kTraits, phi)
