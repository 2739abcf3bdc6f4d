#pragma once
// The averaged (first-order Krylov-Bogoliubov) approximation of a periodic motion of an
// autonomous system, in Cartesian (van der Pol) amplitudes, for orbits that are rotations in one
// periodic coordinate (a ship overtaken by waves: xi_G/lambda falls by one period per encounter)
// or ordinary oscillations (direction 0).
//
// With the phase theta = omega t, the motion is written as
//
//   x(t) = m + a cos(theta) + b sin(theta) + e_rho s P theta / (2 pi)
//
// (rho the rotation coordinate of period P, s = +-1 its direction; s = 0 for a libration), and
// m, a, b are let vary slowly. The van der Pol constraint m' + a' cos + b' sin = 0 and averaging
// over one phase period with m, a, b held fixed give the autonomous slow flow (Krylov &
// Bogoliubov 1947; Nayfeh & Mook, "Nonlinear Oscillations", 1979, sec. 4.2; Sanders, Verhulst &
// Murdock 2007, ch. 2):
//
//   m' = <F(x(theta))> - e_rho s P omega / (2 pi),
//   a' = 2 <F(x(theta)) cos(theta)> - omega b,
//   b' = 2 <F(x(theta)) sin(theta)> + omega a,
//
// <.> the mean over theta in [0, 2 pi). A fixed point of the slow flow is the one-harmonic
// approximation of a periodic orbit (the same equations as first-order harmonic balance); the
// phase is fixed by m_rho (the slow flow is invariant under theta -> theta + delta, so one
// eigenvalue of its Jacobian is zero: the orbit's trivial multiplier). Unknowns (m without m_rho,
// omega, a, b), 3n equations, solved by Newton with the exact Jacobian assembled from the field's
// at the quadrature points.
//
// Stability: the slow flow's Jacobian (Hill's matrix with one harmonic) repeats every Floquet
// exponent at lambda and lambda +- i omega, and where exponents differ by about omega (the
// phase's 0 and a slow surge mode of a ship) the one-harmonic truncation mixes the copies into
// spurious instabilities, so its eigenvalues are kept for inspection only. The multipliers are
// those of the approximate orbit: the monodromy matrix of the variational equation
// dx' = J(x(omega t)) dx over one period (classical Runge-Kutta), as close to the true ones as
// the orbit is. Valid while the motion is close to one harmonic (the wave's force small against
// the calm-water balance); a second, independent estimate of what collocation computes exactly
// (cont/periodic).
//
// Quadrature: the trapezoidal rule on `samples` equal phase steps, exact for trigonometric
// polynomials of degree < samples (spectral for smooth periodic integrands).

#include <complex>
#include <vector>

#include "cont/arclength/settings.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/newton/newton.hpp"

namespace cont {

struct AveragedRotationSettings {
  int samples = 64;           // phase points of the averages
  int monodromy_steps = 512;  // Runge-Kutta steps of the variational equation per period
  NewtonSettings newton = [] {
    NewtonSettings n;
    n.max_iterations = 60;  // from a calm-water guess the first steps are damped
    return n;
  }();
};

struct AveragedRotation {
  Vec mean, cosine, sine;  // m, a, b
  double frequency = 0.0;  // omega [rad/time]
  int rotation = -1;       // rho (-1: none)
  double rotation_period = 0.0;
  int direction = 0;                      // s
  std::vector<Complex> slow_eigenvalues;  // of the slow flow's Jacobian, 3n (see above)
  std::vector<Complex> multipliers;       // of the approximate orbit, n
  NewtonResult newton;

  double period() const { return 2.0 * 3.14159265358979323846 / frequency; }
  /// x at phase theta.
  Vec state_at(double theta) const;
  /// The largest |multiplier| apart from the trivial one (the one nearest 1).
  double dominant_multiplier() const;
};

/// The averaged approximation of the periodic motion of `field` at p from the guess (mean,
/// omega; a = b = 0), rotation coordinate `rotation` (period from field.periodic_coordinates())
/// with direction s = +-1, or rotation = -1 for a libration. Throws NumericalError("averaged
/// rotation", what Newton tried) if Newton does not converge.
AveragedRotation averaged_rotation(const VectorField& field, const Vec& p, const Vec& mean_guess,
                                   double frequency_guess, int rotation, int direction,
                                   const AveragedRotationSettings& settings = {});

}  // namespace cont
