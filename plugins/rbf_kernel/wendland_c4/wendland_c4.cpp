// rbf_kernel plugin wendland_c4: Wendland's phi_{3,2}, scaled so that phi(0) = 1: C^4, positive definite in
// R^3.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<6>(r, {1.0, 6.0, 35.0 / 3}); }

constexpr rbf_plugin::Traits kTraits{"wendland",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/4};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(wendland_c4, "Wendland phi_{3,2}: (1-r)^6 (35r^2 + 18r + 3) / 3, C4, PD in R^3",
                      kTraits, phi)
