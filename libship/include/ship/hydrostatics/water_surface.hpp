#pragma once
// The water around the ship, seen from its horizontal frame (hydrostatics/attitude.hpp): calm
// water, or a regular wave frozen at the ship's position on it (quasi-static: the wave-fixed
// frame of seed 002 moves with the celerity, so in it the surface does not change).
//
// Wave (convention of waves/regular_wave.hpp): xi along the direction of travel, origin at a
// trough, elevation zeta(xi) = -(H/2) cos(k xi), positive up; the crests are at xi = +-lambda/2.
// The ship's G is at xi_G and its heading chi is measured from the wave direction, + starboard
// (chi = 0 following sea): a point at (x_h, y_h) of the horizontal frame lies at
//   xi = xi_G + x_h cos(chi) - y_h sin(chi)
// (the kinematics d xi_G/dt = u cos chi - v sin chi - c of seed 002).
//
// Pressure below the surface (z_h down, Z = depth below the calm-water plane, Z_s = Z + zeta the
// depth below the local surface; deep water):
//   hydrostatic    p = rho g Z_s                     the wave as a frozen waterline, no Smith
//                                                    effect (SGISC's GZ on a wave);
//   froude-krylov  p = rho g (Z + zeta e^{-k Z_s})  Airy incident-wave pressure with Wheeler
//                                                    stretching (J.D. Wheeler, J. Petrol. Tech.
//                                                    22, 1970): the Smith effect; linear Airy
//                                                    p = rho g (Z + zeta e^{-k Z}) for small H.
// Both vanish on the surface, so the force on the hull is the volume integral of -grad p over
// the immersed volume (Gauss; hydrostatics/hull_integrator.hpp).

#include <cmath>

#include "ship/waves/regular_wave.hpp"

namespace ship {

enum class WavePressure { Hydrostatic, FroudeKrylov };

class WaterSurface {
 public:
  /// Calm water.
  WaterSurface() = default;
  /// A regular wave with the ship's G at xi_G [m] (0: trough at G) and heading chi [rad].
  WaterSurface(const RegularWave& wave, double xi_g, double heading)
      : amplitude_(wave.amplitude()),
        k_(wave.wave_number()),
        xi_g_(xi_g),
        cos_(std::cos(heading)),
        sin_(std::sin(heading)) {}

  bool calm() const { return amplitude_ == 0.0; }
  double amplitude() const { return amplitude_; }  // zeta_a = H/2 [m]
  double wave_number() const { return k_; }        // k [1/m]
  double cos_heading() const { return cos_; }
  double sin_heading() const { return sin_; }

  /// xi of the horizontal-frame point (x_h, y_h).
  double xi(double xh, double yh) const { return xi_g_ + xh * cos_ - yh * sin_; }
  /// zeta at xi [m], up.
  double elevation_at(double xi) const { return -amplitude_ * std::cos(k_ * xi); }
  /// d zeta / d xi.
  double slope_at(double xi) const { return amplitude_ * k_ * std::sin(k_ * xi); }

 private:
  double amplitude_ = 0.0, k_ = 0.0, xi_g_ = 0.0, cos_ = 1.0, sin_ = 0.0;
};

}  // namespace ship
