#pragma once
// Regular (Airy, linear) wave travelling in +xi, in deep water or at finite depth h.
// Sign convention (seed 002, DESIGN.md): the wave-fixed frame has its origin at a trough and
// moves with the celerity c; elevation zeta(xi) = -(H/2) cos(k xi) (positive up), so the crest
// is at xi = +-lambda/2. In the earth frame xi = x - c t: zeta(x, t) = -(H/2) cos(k x - omega t).
// Depth z is measured down from the calm-water plane (z = 0 at the surface, z = h at the bed).
//
// Kinematics (Airy theory; e.g. R.G. Dean & R.A. Dalrymple, "Water Wave Mechanics for Engineers
// and Scientists", 1991, ch. 3), with a = H/2 and E(z) = cosh(k (h - z)) / cosh(k h),
// F(z) = sinh(k (h - z)) / sinh(k h) (deep water: both e^{-k z}):
//   dynamic pressure   p_d = rho g zeta E(z)                                     [Pa]
//   velocity along xi   u  = -a omega cosh(k (h - z))/sinh(k h) cos(k xi)          [m/s]
//   velocity, z down    w  =  a omega F(z) sin(k xi)                               [m/s]
// so that under the crest (cos(k xi) = -1) the water moves forward with the wave, and the
// surface moves up (w < 0) on the front face (-lambda/2 < xi < 0, the downslope) as the wave
// advances.

#include <limits>

#include "ship/math/constants.hpp"

namespace ship {

inline constexpr double kGravity = 9.80665;  // m/s^2 (standard gravity)

struct RegularWave {
  double length = 0.0;                                     // lambda [m]
  double height = 0.0;                                     // H, crest to trough [m]
  double depth = std::numeric_limits<double>::infinity();  // h [m]; infinity: deep water

  static RegularWave from_ratios(double ship_length, double lambda_over_l, double steepness) {
    const double lambda = lambda_over_l * ship_length;
    return {lambda, steepness * lambda};
  }
  /// The wave of frequency omega [rad/s] and height H at depth h (dispersion solved for k).
  static RegularWave from_frequency(double omega, double height,
                                    double depth = std::numeric_limits<double>::infinity());

  double wave_number() const { return 2.0 * kPi / length; }  // k = 2 pi / lambda
  double frequency() const;                                  // omega, omega^2 = g k tanh(k h)
  double celerity() const;                                   // c = omega / k
  double group_velocity() const;                             // d omega / dk
  double amplitude() const { return 0.5 * height; }          // zeta_w = H / 2
  double steepness() const { return height / length; }       // H / lambda
  double period() const { return 2.0 * kPi / frequency(); }
  bool deep() const { return depth == std::numeric_limits<double>::infinity(); }
  /// Encounter frequency omega_e = omega - k U cos(chi) for a ship at speed U, heading chi
  /// from the wave direction (chi = 0: following sea). Negative when the ship overtakes the wave.
  double encounter_frequency(double speed, double heading) const;

  /// zeta(xi) [m] in the wave-fixed frame.
  double elevation(double xi) const;
  /// p_d(xi, z) [Pa] for water density rho, depth z >= 0 below the calm level.
  double dynamic_pressure(double xi, double z, double water_density) const;
  /// Particle velocity (u along xi, w down) [m/s] at (xi, z).
  void velocity(double xi, double z, double& u, double& w) const;
};

}  // namespace ship
