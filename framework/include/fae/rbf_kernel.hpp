#pragma once
// Plugin kind rbf_kernel: a radial function phi(r) for scattered-data interpolation.
// r is the distance divided by the support radius rho for compactly supported kernels
// (phi(r) = 0 for r >= 1), and by a shape scale for global ones.
#include <span>

#include "fae/plugin.hpp"

namespace fae {

class RbfKernel : public Plugin {
 public:
  static constexpr PluginKind kKind = PluginKind::rbf_kernel;

  virtual bool compact() const = 0;  // zero for r >= 1
  // Lowest degree of the polynomial term that makes the interpolation system uniquely
  // solvable for any distinct points: -1 none needed (positive definite), 0 constant,
  // 1 linear (conditionally positive definite of order 1 or 2).
  virtual int polynomial_degree() const = 0;
  // Strictly positive definite in R^3 (so the plain system A w = y is solvable).
  virtual bool positive_definite() const = 0;
  // Smoothness class C^k of phi(|x|) in R^3 (-1 for C-infinity).
  virtual int smoothness() const = 0;
  // phi at each r; one virtual call per batch.
  virtual void evaluate(std::span<const double> r, std::span<double> phi) const noexcept = 0;

  double operator()(double r) const noexcept {
    double out = 0;
    evaluate({&r, 1}, {&out, 1});
    return out;
  }
};

}  // namespace fae
