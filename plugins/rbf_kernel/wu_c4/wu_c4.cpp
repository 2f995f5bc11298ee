// rbf_kernel plugin wu_c4: Wu's psi_{1,3}: C^4 (first odd power r^5; (1-r)^6 at the edge), positive definite
// in R^3.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<6>(r, {6.0, 36.0, 82.0, 72.0, 30.0, 5.0}); }

constexpr rbf_plugin::Traits kTraits{"wu",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/4};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(wu_c4, "Wu psi_{1,3}: (1-r)^6 (6 + 36r + 82r^2 + 72r^3 + 30r^4 + 5r^5), C4, PD in R^3",
                      kTraits, phi)
