// rbf_kernel plugin wu_c0: Wu's psi_{3,3}: C^0 (phi'(0) = -35; (1-r)^4 at the edge), positive definite in
// R^7.
#include <cmath>

#include "../rbf_kernel_plugin.hpp"

namespace fae {
namespace {

double phi(double r) { return rbf_plugin::truncated_power_times<4>(r, {16.0, 29.0, 20.0, 5.0}); }

constexpr rbf_plugin::Traits kTraits{"wu",
                                     /*compact=*/true,
                                     /*polynomial_degree=*/-1,
                                     /*positive_definite=*/true,
                                     /*definiteness_sign=*/1,
                                     /*smoothness=*/0};

}  // namespace
}  // namespace fae

FAE_RBF_KERNEL_PLUGIN(wu_c0, "Wu psi_{3,3}: (1-r)^4 (16 + 29r + 20r^2 + 5r^3), C0, PD in R^3", kTraits, phi)
