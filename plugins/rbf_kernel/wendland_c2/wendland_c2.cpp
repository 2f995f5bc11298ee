// rbf_kernel plugin wendland_c2: Wendland's phi_{3,1}: C^2, positive definite in R^3.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<4>(r, {1.0, 4.0}); }

constexpr rbf_plugin::Traits kTraits{"wendland",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/2};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(wendland_c2, "Wendland phi_{3,1}: (1-r)^4 (4r + 1), C2, PD in R^3", kTraits, phi)
