// rbf_kernel plugin paper_phi31: phi_{3,1} exactly as printed in the FAE paper. The paper says C^4; phi'(0) =
// -72: C^0. Its Fourier transform on R^3 tested positive (docs/rbf-kernels.md).
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) {
  return rbf_plugin::truncated_power_times<6>(r, {6.0, -36.0, 82.0, -72.0, 30.0, -5.0});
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
    paper_phi31, "phi_{3,1} as published: (1-r)^6 (6 - 36r + 82r^2 - 72r^3 + 30r^4 - 5r^5), C0, PD (tested)",
    kTraits, phi)
