#pragma once
// The collocation equations of one mesh interval, shared by every boundary-value problem that is
// discretised on a CollocationMesh (periodic orbits, connecting orbits):
//
//   r_k = u'(tau_k) - T f(T tau_k, u(tau_k); p)     at the NCOL Gauss points tau_k of interval j,
//
// u the polynomial through the interval's NCOL + 1 representation values (collocation_mesh.hpp),
// t = T tau the time on [0, T]. With derivatives: the (n NCOL) x (n (NCOL + 1)) block
// d r / d u_{j,i} with the field's exact Jacobian, the columns d r / d p_q of the free parameters,
// and on request the column d r / d T.

#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/periodic/collocation_mesh.hpp"

namespace cont {

struct CollocationIntervalTerms {
  Mat residual;  // n x NCOL (column k: Gauss point k)
  Mat du;        // (n NCOL) x (n (NCOL + 1)), d r / d u_{j,i}
  Mat dT;        // (n NCOL) x 1, d r / d T = -(f + T tau f_t); f_t (forced fields only) by central
                 // differences of f in t
  Mat dp;        // (n NCOL) x nfree, d r / d p_q = -T f_p(:, free[q])
};

/// The terms of interval j for the values U (n x mesh.points()) at time scale T and parameters p.
/// `derivatives` = false gives the residual only; `period_column` asks for dT (otherwise left
/// empty); `forced` says that f depends explicitly on t (then dT includes T tau f_t).
CollocationIntervalTerms collocation_interval(const VectorField& field, const CollocationMesh& mesh,
                                              const Mat& U, double T, const Vec& p,
                                              const std::vector<int>& free, int j, bool derivatives,
                                              bool period_column, bool forced);

}  // namespace cont
