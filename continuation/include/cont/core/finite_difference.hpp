#pragma once
// Central finite-difference Jacobians: the fallback for models without exact derivatives and the
// oracle that tests exact (AutoDiff) Jacobians against. Step h_j = cbrt(eps) * max(1, |x_j|),
// truncation error O(h^2) ~ 1e-11 relative for smooth fields.

#include <algorithm>
#include <cmath>
#include <limits>

#include "cont/core/types.hpp"

namespace cont {

class VectorField;

/// The central-difference step at x: cbrt(eps) max(1, |x|), which balances the O(h^2)
/// truncation error against the O(eps/h) rounding error.
inline double central_difference_step(double x) {
  return std::cbrt(std::numeric_limits<double>::epsilon()) * std::max(1.0, std::abs(x));
}

/// fx = df/dx and, if fp != nullptr, fp = df/dp, by central differences.
void finite_difference_jacobian(const VectorField& field, double t, const Vec& x, const Vec& p,
                                Mat& fx, Mat* fp);

}  // namespace cont
