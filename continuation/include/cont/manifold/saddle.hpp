#pragma once
// Hyperbolic equilibria with a one-dimensional unstable or stable manifold, and the local
// expansion of that manifold (the start of every manifold computation and connecting orbit).
//
// At an equilibrium x* with Jacobian A = f_x(x*; p), a simple real eigenvalue lambda with right
// eigenvector v (A v = lambda v) and left eigenvector w (w^T A = lambda w^T, w^T v = 1) spans a
// one-dimensional invariant manifold W tangent to v: the unstable manifold if lambda is the only
// eigenvalue with Re > 0, the stable manifold if it is the only one with Re < 0. In the
// parametrisation method (Cabre, Fontich & de la Llave 2003) W = {K(e)} with K conjugating the
// flow to e' = lambda e, i.e. f(K(e)) = lambda e K'(e). Expanding K(e) = x* + e v + e^2 h + O(e^3)
// gives at second order
//
//   (2 lambda I - A) h = (1/2) f_xx[v, v],
//
// solvable when 2 lambda is not an eigenvalue of A (no resonance). The linear seed x* + e v
// therefore lies e^2 |h| + O(e^3) off the manifold: manifold_seed_distance() picks e from that
// estimate.

#include <optional>

#include "cont/arclength/settings.hpp"
#include "cont/core/vector_field.hpp"

namespace cont {

/// A simple real eigenvalue of f_x at an equilibrium with its eigenvectors.
struct EigenDirection {
  double eigenvalue = 0.0;  // lambda
  Vec right;                // v, unit Euclidean norm; sign: largest component positive
  Vec left;                 // w, normalised so that w^T v = 1
};

struct Saddle {
  Vec x;                                   // the equilibrium x*
  Vec p;                                   // parameters
  CVec eigenvalues;                        // of f_x(x*; p), by decreasing real part
  int unstable_dimension = 0;              // eigenvalues with Re > 0
  int stable_dimension = 0;                // eigenvalues with Re < 0
  std::optional<EigenDirection> unstable;  // if unstable_dimension == 1 (and it is real)
  std::optional<EigenDirection> stable;    // if stable_dimension == 1 (and it is real)
  double leading_stable_rate = 0.0;        // max Re over the stable eigenvalues (< 0; 0 if none)
  double leading_unstable_rate = 0.0;      // min Re over the unstable eigenvalues (> 0; 0 if none)

  bool hyperbolic() const { return unstable_dimension + stable_dimension == x.size(); }
};

/// The eigen-data of f_x at x (no correction: x must be an equilibrium). Throws
/// NumericalError("saddle", ...) if an eigenvalue has |Re| below 1e-10 (1 + ||A||): not
/// hyperbolic.
Saddle analyse_saddle(const VectorField& field, const Vec& x, const Vec& p);

/// Newton from x_guess to an equilibrium at p (find_equilibrium), then analyse_saddle().
Saddle locate_saddle(const VectorField& field, const Vec& x_guess, const Vec& p,
                     const NewtonSettings& newton = {});

/// The simple real eigenvalue of A nearest to `target` with its unit right and (w^T v = 1)
/// left eigenvectors; the right vector is oriented to have a positive dot product with
/// `orientation` when given (else its largest component is positive). nullopt if that
/// eigenvalue is complex.
std::optional<EigenDirection> eigen_direction(const Mat& A, double target,
                                              const Vec* orientation = nullptr);

/// h of the second-order expansion K(e) = x* + e v + e^2 h of the one-dimensional manifold of
/// `direction` at the equilibrium x (see above); f_xx[v, v] by central differences of exact
/// Jacobians (second_derivatives.hpp). Non-finite if 2 lambda is (numerically) an eigenvalue.
Vec manifold_second_order_term(const VectorField& field, const Vec& x, const Vec& p,
                               const EigenDirection& direction);

/// The seed distance e (in the norm |y|_s = sqrt(sum (y_i / scale_i)^2)) at which the linear
/// seed x* + e v deviates from the manifold by `tolerance`: e = sqrt(tolerance / |h|_s), clamped
/// to [min_distance, max_distance] (max_distance if h = 0 or is not finite, e.g. in a linear
/// system). The deviation e^2 |h|_s is returned in *error_estimate if given.
double manifold_seed_distance(const Vec& h, const Vec& scale, double tolerance, double min_distance,
                              double max_distance, double* error_estimate = nullptr);

}  // namespace cont
