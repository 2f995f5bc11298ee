// rbf_kernel plugin wu_c2: Wu's psi_{2,3}: C^2 (first odd power r^3; (1-r)^5 at the edge), positive definite
// in R^5.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<5>(r, {8.0, 40.0, 48.0, 25.0, 5.0}); }

constexpr rbf_plugin::Traits kTraits{"wu",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/2};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(wu_c2, "Wu psi_{2,3}: (1-r)^5 (8 + 40r + 48r^2 + 25r^3 + 5r^4), C2, PD in R^3", kTraits,
                      phi)
