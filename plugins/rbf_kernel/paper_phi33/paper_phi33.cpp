// rbf_kernel plugin paper_phi33: phi_{3,3} exactly as printed in the FAE paper. C^0 as the paper says
// (phi'(0) = -93), positive on [0, 1); its Fourier transform on R^3 tested positive (docs/rbf-kernels.md).
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<4>(r, {16.0, -29.0, 20.0, -5.0}); }

constexpr rbf_plugin::Traits kTraits{"published",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/0};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(paper_phi33,
                      "phi_{3,3} as published: (1-r)^4 (16 - 29r + 20r^2 - 5r^3), C0, PD (tested)", kTraits,
                      phi)
