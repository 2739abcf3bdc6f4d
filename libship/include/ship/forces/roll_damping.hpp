#pragma once
// Roll damping from the extinction curve of a free roll-decay test (seed 002, Table 1 footnote;
// the Japanese convention, e.g. Y. Himeno, "Prediction of ship roll damping -- state of the art",
// Univ. Michigan NAME 239, 1981):
//
//   delta_phi = a phi_m + b phi_m^2,
//
// delta_phi the decrement between successive swings (half a period apart), phi_m their mean.
// a is dimensionless; b has the unit of 1/angle, so b [1/rad] = b [1/deg] x 180/pi.
//
// Equivalent roll equation, normalised by the virtual moment of inertia:
//
//   phi'' + 2 alpha phi' + beta phi' |phi'| + omega^2 phi = 0,
//
// Energy balance over a half cycle of phi = phi_m cos(omega t) (small damping): the linear term
// dissipates pi alpha omega phi_m^2, the quadratic one (4/3) beta omega^2 phi_m^3, and the energy
// (omega^2/2) phi^2 falls by omega^2 phi_m delta_phi, hence (seed-002 digest 4.6, derived)
//
//   a = pi alpha / omega,  b = (4/3) beta   <=>   alpha = a omega / pi,  beta = 3 b / 4,
//
// and the equivalent linear damping at amplitude phi_m is alpha_eq = alpha + (4/(3 pi)) beta
// omega phi_m.

namespace ship {

struct RollDamping {
  double alpha = 0.0;              // linear coefficient [1/s]
  double beta = 0.0;               // quadratic coefficient [1/rad]
  double natural_frequency = 0.0;  // omega_phi [rad/s] at which a was measured

  /// From the extinction coefficients a [-] and b [1/rad] at roll frequency omega [rad/s].
  static RollDamping from_extinction(double a, double b_per_rad, double omega);

  double extinction_a() const;  // a = pi alpha / omega
  double extinction_b() const;  // b = 4 beta / 3 [1/rad]
  /// Decrement per swing a phi_m + b phi_m^2 [rad] at mean swing phi_m [rad].
  double decrement(double mean_swing) const;
  /// alpha_eq [1/s] at amplitude phi_m [rad].
  double equivalent_linear(double amplitude) const;
};

}  // namespace ship
