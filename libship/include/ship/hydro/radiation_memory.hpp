#pragma once
// Fluid memory of the radiation force (Cummins 1962; Ogilvie 1964; seed-000/001 digests): in
// the time domain the radiation force of one mode is
//   F(t) = -A_inf x''(t) - int_0^t K(t - s) x'(s) ds,
// with the retardation function K(t) = (2/pi) int_0^inf B(w) cos(w t) dw, whose transform is
//   K^(i w) = int_0^inf K(t) e^{-i w t} dt = B(w) + i w (A(w) - A_inf).
// The convolution is replaced by a linear state-space system (Perez & Fossen, "Time- vs.
// frequency-domain identification of parametric radiation force models for marine
// structures at zero speed", MIC 29, 2008): K^(s) ~ P(s)/Q(s), Q monic of degree n with its
// roots in the left half-plane (a stable system), P of degree n - 1 with P(0) = 0 (K^(0) = 0:
// no damping at zero frequency), i.e. K(0) = the leading coefficient of P (relative degree 1).
//
// Fit: linear least squares in the coefficients of P and Q (Levy 1959), iterated with the
// weights 1/|Q_prev(i w)|^2 so that the error minimised tends to the true relative error
// (Sanathanan & Koerner 1963); unstable roots of Q are reflected into the left half-plane
// and P refitted with Q fixed (linear). The order grows from 2 until the fit error
//   max_k |K^_fit(i w_k) - K^_k| / max_k |K^_k|
// is below the target and the fit is passive (Re K^(i w) >= 0: the memory only dissipates), or
// max_order is reached (then the best fit is returned, passive ones first, with its error and
// whether it is passive). Samples at irregular frequencies of the section method must be left
// out: the fit reproduces their spurious resonance as a lightly damped pole pair, which is not
// passive.
#include <Eigen/Core>
#include <complex>
#include <vector>

namespace ship {

/// K(t) at the times t from sampled damping B(w_k), w_k increasing: the trapezoid rule on the
/// samples with B = 0 beyond the last (B(0) = 0 is taken at w = 0 if the grid starts above).
std::vector<double> retardation_function(const std::vector<double>& omega,
                                         const std::vector<double>& damping,
                                         const std::vector<double>& t);

/// A stable single-input single-output system x' = A x + B u, y = C x approximating the memory
/// term: y = int K(t - s) u(s) ds for u = the velocity, K(t) = C e^{A t} B.
struct RadiationMemory {
  Eigen::MatrixXd A;
  Eigen::VectorXd B;
  Eigen::RowVectorXd C;
  double fit_error = 0.0;  // max relative error of K^ over the fitted frequencies
  bool passive = false;    // Re K^(i w) >= 0 (to 1e-3 of max |K^|) for 0 < w <= 4 w_max

  int order() const { return static_cast<int>(A.rows()); }
  std::complex<double> transfer(double omega) const;  // C (i w I - A)^-1 B
  double kernel(double t) const;                      // C e^{A t} B
  bool stable() const;                                // every eigenvalue of A has Re < 0
};

/// Fits K^(i w_k) = B_k + i w_k (A_k - A_inf) on the samples (w_k > 0). A coupling kernel
/// (K35 of heave and pitch) need not be passive by itself: `require_passive` = false stops at the
/// first order within the target whatever the sign of Re K^ (passivity is then the concern of
/// the matrix of kernels, e.g. SixDof). Throws
/// std::invalid_argument for fewer samples than 2 max_order + 1 or non-positive frequencies.
RadiationMemory fit_radiation_memory(const std::vector<double>& omega,
                                     const std::vector<double>& added_mass,
                                     const std::vector<double>& damping, double added_mass_infinity,
                                     double target_error = 0.05, int max_order = 10,
                                     bool require_passive = true);

}  // namespace ship
