#pragma once
// Uncoupled surge of a ship in a regular following sea (SGISC Level 2 surf-riding model;
// ship-stability-anchors.md 1.2, seed-002 digest 4.1):
//
//   (m + m_x) du/dt = T(u; n) - R(u) - f sin(k xi_G),     d xi_G/dt = u - c,
//
// in the wave-fixed frame. Sign convention (seed 002): the origin is at a wave trough, xi points
// in the direction of wave travel and the frame moves with the celerity c; xi_G is the position
// of the ship's centre of gravity, so the crests are at xi_G = +-lambda/2 and the downslope (the
// surface falls in the direction of travel, bow lower than stern) is -lambda/2 < xi_G < 0, where
// the Froude-Krylov force -f sin(k xi_G) > 0 pushes the ship forward.
// f is the SGISC sectional Froude-Krylov amplitude (forces/froude_krylov_surge.hpp); its phase
// for an asymmetric hull is absorbed into the origin of xi_G.
//
// State x = (xi_G / lambda, u): xi_G/lambda is periodic with period 1 (periodic_coordinates()).
// Parameters (names as on the command line):
//   fn             nominal Froude number u0/sqrt(g L) of the calm-water speed at the propeller
//                  rate n; n follows in closed form (propulsion/calm_water_speed.hpp);
//   lambda_over_l  wavelength over L_bp;
//   steepness      H / lambda.
// Written once as a template over the scalar; AutoDiffVectorField gives the exact Jacobian.
// Propeller max_rate is not enforced here (analyses check it with the InputError API).

#include <array>
#include <cmath>
#include <vector>

#include "cont/core/autodiff_vector_field.hpp"
#include "ship/definition/ship.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/propulsion/calm_water_speed.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

class Surge1Dof : public cont::AutoDiffVectorField<Surge1Dof> {
 public:
  enum Index { kPosition = 0, kSpeed = 1 };  // state components
  enum ParameterIndex { kFn = 0, kLambdaOverL = 1, kSteepness = 2 };

  explicit Surge1Dof(const Ship& ship);

  std::string name() const override { return "surge-1dof"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"xi_over_lambda", "u"}; }
  std::vector<cont::PeriodicCoordinate> periodic_coordinates() const override {
    return {{kPosition, 1.0}};
  }

  template <class S>
  void evaluate(double /*t*/, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::sin;
    using std::sqrt;
    const S lambda = p[kLambdaOverL] * length_;
    const S k = 2.0 * kPi / lambda;
    const S c = sqrt(kGravity / k);
    const S height = p[kSteepness] * lambda;
    const S amplitude = surge_force_amplitude(hull_, rho_, k, height);
    const S n = propeller_rate_for_speed(thrust_, resistance_, S(p[kFn] * sqrt_gl_));
    const S& u = x[kSpeed];
    f[kPosition] = (u - c) / lambda;
    f[kSpeed] = (thrust_(u, n) - resistance_(u) - amplitude * sin(2.0 * kPi * x[kPosition])) /
                virtual_mass_;
  }

  // Wave and forcing at parameter p (plain double helpers for analyses and tests).
  RegularWave wave(const cont::Vec& p) const;
  double celerity(const cont::Vec& p) const { return wave(p).celerity(); }
  double surge_force_amplitude_at(const cont::Vec& p) const;  // f [N]
  double propeller_rate(const cont::Vec& p) const;            // n [1/s], NaN if none
  double virtual_mass() const { return virtual_mass_; }       // m + m_x [kg]
  double length() const { return length_; }
  const Resistance& resistance() const { return resistance_; }
  const ThrustPolynomial& thrust() const { return thrust_; }

  /// Surf-riding equilibria u = c, sin(k xi) = (T(c; n) - R(c))/f, with xi/lambda in (-1/2, 1/2]:
  /// {trough side (cos k xi > 0), crest side (cos k xi < 0)}; empty if |T - R| > f.
  std::vector<cont::Vec> surf_riding_equilibria(const cont::Vec& p) const;

 private:
  double length_, rho_, virtual_mass_, sqrt_gl_;
  Hull hull_;
  Resistance resistance_;
  ThrustPolynomial thrust_;
  cont::Parameters parameters_;
};

}  // namespace ship

// Its AutoDiff code is compiled once, in surge_1dof.cpp (see cont/core/autodiff_vector_field.hpp).
extern template class cont::AutoDiffVectorField<ship::Surge1Dof>;
