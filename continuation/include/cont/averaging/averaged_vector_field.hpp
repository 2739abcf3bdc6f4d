#pragma once
// First-order averaging of a periodically forced system in standard form
//
//   x' = eps F(x, t; p),   F(x, t + T; p) = F(x, t; p),   T = field.forcing_period(p),
//
// (Sanders, Verhulst & Murdock, "Averaging Methods in Nonlinear Dynamical Systems", 2007,
// thm 2.8.1 and 6.3.2): the averaged field
//
//   <F>(x; p) = (1/T) int_0^T F(x, t; p) dt
//
// is autonomous. A hyperbolic fixed point x* of <F> is, for eps small enough, O(eps) close to a
// unique T-periodic orbit of the original system with the same stability type: the Floquet
// exponents of the orbit are eps times the eigenvalues of d<F>/dx at x*, plus O(eps^2). So periodic
// orbits and their stability are found by continuing equilibria of AveragedVectorField with the
// equilibrium engine (cont/equilibrium).
//
// Quadrature (AveragingQuadrature): the composite m-point Gauss-Legendre rule on N equal panels
// of [0, T],
//
//   <F> ~ (1/N) sum_{j=0}^{N-1} sum_{i=1}^{m} w_i F(x, (j + z_i) T / N),
//
// with z_i, w_i the Gauss nodes and weights on [0, 1]. For exp(2 pi i k t / T) the panel sum
// sum_j exp(2 pi i k j / N) vanishes unless N divides k, so the rule is exact (to rounding) for
// every trigonometric polynomial of degree <= N - 1, whatever m; at degree k = N, 2N, ... its
// error is that of the m-point Gauss rule for exp(2 pi i (k/N) z) on [0, 1] (it decays like
// (pi k / N)^(2m) / (2m)!). m > 1 pays off for integrands that are only piecewise smooth: on each
// panel the rule is exact for algebraic polynomials of degree 2m - 1.
//
// Jacobians. d<F>/dx is the same quadrature of dF/dx (the wrapped field's exact Jacobian,
// AutoDiff for AutoDiffVectorField models): the exact derivative of the computed average. If the
// period depends on the parameters, differentiating (1/T) int_0^T F dt = int_0^1 F(x, T s; p) ds
// and integrating s dF/dt by parts over one period gives, without any time derivative of F,
//
//   d<F>/dp = <dF/dp> + (dT/dp / T) (F(x, 0; p) - <F>(x; p)).
//
// For a parameter the period does not depend on this is <dF/dp>, exact in the same sense as
// d<F>/dx. For one it does depend on (a forcing frequency), dF/dp at fixed t carries a factor t
// (d/dw sin(w t) = t cos(w t)) that is not periodic, so the rule integrates <dF/dp> with its
// algebraic order 2m (error O((T/N)^(2m)), ~1e-10 relative at the defaults), and dT/dp is a
// fourth-order central difference of VectorField::forcing_period (an explicit formula in every
// model; relative error ~1e-11; exactly 0 for parameters it does not depend on, checked by
// evaluation). These are the only inexact pieces.

#include <optional>
#include <string>
#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/periodic/periodic_orbit.hpp"

namespace cont {

struct AveragingQuadrature {
  int panels = 16;  // N: exact for trigonometric polynomials of degree <= N - 1
  int points = 4;   // m: Gauss-Legendre points per panel

  int evaluations() const { return panels * points; }
};

class AveragedVectorField final : public VectorField {
 public:
  /// Wraps `field`, which must be periodically forced (forcing_period(p) given for every p it
  /// is evaluated at) and must outlive the wrapper. Throws InputError("averaging", ...) for a
  /// quadrature with panels < 1 or points < 1 or > 32.
  explicit AveragedVectorField(const VectorField& field, AveragingQuadrature quadrature = {});

  std::string name() const override { return "averaged " + field_.name(); }
  int dim() const override { return field_.dim(); }
  const Parameters& parameters() const override { return field_.parameters(); }
  std::vector<std::string> state_names() const override { return field_.state_names(); }
  std::vector<PeriodicCoordinate> periodic_coordinates() const override {
    return field_.periodic_coordinates();
  }
  std::optional<double> forcing_period(const Vec& /*p*/) const override { return std::nullopt; }

  /// <F>(x; p); t is ignored (the averaged field is autonomous).
  void rhs(double t, const Vec& x, const Vec& p, Vec& f) const override;
  void jacobian(double t, const Vec& x, const Vec& p, Mat& fx, Mat* fp) const override;

  const VectorField& field() const { return field_; }
  const AveragingQuadrature& quadrature() const { return quadrature_; }
  /// The period T(p) of the wrapped field; throws NumericalError if it has none or T <= 0.
  double period(const Vec& p) const;
  /// The quadrature nodes in [0, 1) (times T: the sample times) and their weights (sum 1).
  const Vec& nodes() const { return nodes_; }
  const Vec& weights() const { return weights_; }

 private:
  Vec period_gradient(const Vec& p, double T) const;

  const VectorField& field_;
  AveragingQuadrature quadrature_;
  Vec nodes_, weights_;
};

/// The T-periodic orbit that first-order averaging predicts at a fixed point x* of the averaged
/// field: x(t) = x* for all t (the O(eps) oscillation is dropped), on a uniform mesh of `ntst`
/// intervals and degree `ncol`, period T(p) times `subharmonic`. A start for
/// correct_periodic_orbit() on the original field (cont/periodic).
PeriodicOrbit averaged_orbit_guess(const AveragedVectorField& averaged, const Vec& fixed_point,
                                   const Vec& p, int ntst, int ncol, int subharmonic = 1);

}  // namespace cont
