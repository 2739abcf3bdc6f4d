#pragma once
// Floquet multipliers of a shooting orbit from its segment monodromies M_k = d phi_k / d x_k
// (shooting_problem.hpp). The monodromy matrix is M = M_{K-1} ... M_0.
//
// PeriodicSchur (default): the product is never formed; orthogonal iteration around the cycle of
// factors gives the multipliers with their moduli as sums of logarithms (the algorithm of
// floquet.hpp, periodic_schur_multipliers), so multipliers of moduli 1e+-100 keep their relative
// accuracy.
// MonodromyEigenvalues: eig() of the formed product. Cheap, and a cross-check of the former where
// max|mu| / min|mu| is moderate; the small multipliers are lost in the rounding of the large
// ones beyond that.
//
// Accuracy of both is that of the sensitivities, i.e. of the integration tolerances.

#include <vector>

#include "cont/periodic/periodic_orbit.hpp"
#include "cont/periodic/shooting_problem.hpp"

namespace cont {

/// Multipliers of the product factors[K-1] ... factors[0] by `method`, classified (trivial
/// multiplier of an autonomous orbit, unstable count).
FloquetMultipliers monodromy_product_multipliers(const std::vector<Mat>& factors, bool autonomous,
                                                 ShootingFloquetMethod method);

/// The multipliers of the orbit at the unknowns u of `problem` (method from its settings unless
/// given).
FloquetMultipliers shooting_multipliers(const MultipleShootingProblem& problem, const Vec& u);
FloquetMultipliers shooting_multipliers(const MultipleShootingProblem& problem, const Vec& u,
                                        ShootingFloquetMethod method);

}  // namespace cont
