#pragma once
// Uncoupled roll in longitudinal/quartering regular waves with a periodically varying restoring
// arm (seed 002 eq. 4.1; Kerwin 1955), extended by a quadratic damping term:
//
//   phi'' + 2 alpha phi' + c2 phi'|phi'| + omega^2 (1 + M cos(w_e t)) phi + omega^2 beta phi^3
//       = omega^2 e sin(w_e t),                 w_e = 2 nu omega,   e = zeta_w k gamma sin(chi).
//
// c2 = 0 is eq. (4.1) exactly. Sign conventions: phi > 0 heels to starboard (starboard side
// down, seed 002); t = 0 is when the restoring is largest (wave trough amidships for M > 0, where
// the waterplane is widest), so the crest passes amidships at w_e t = pi; the excitation
// e sin(w_e t) is the wave-slope moment per unit virtual inertia (zero in a following or head
// sea, chi = 0 or pi). The encounter frequency of a wave of frequency w_wave and number k met at
// speed U and heading chi (0 = following sea) is w_e = w_wave - k U cos(chi); the model takes its
// modulus through the tuning nu = |w_e| / (2 omega), the field's ratio for low cycle resonance
// (principal parametric roll at nu = 1: the roll period is twice the encounter period).
//
// State x = (phi, p = phi') [rad, rad/s]. Parameters (names as on the command line):
//   tuning             nu = w_e / (2 omega) [-]
//   gm_variation       M [-]: GM(t) = GM (1 + M cos(w_e t))
//   gz_cubic           beta [1/rad^2]: GZ = GM (phi + beta phi^3); beta < 0 softening
//   damping            alpha [1/s] (= a omega / pi from the extinction coefficient a)
//   quadratic_damping  c2 [1/rad] (= 3 b / 4 from the extinction coefficient b)
//   roll_excitation    e = zeta_w k gamma sin(chi) [rad]
//   natural_frequency  omega = 2 pi / T_phi [rad/s]
// forcing_period(p) = 2 pi / w_e = pi / (nu omega): collocation treats it as forced; the
// low-cycle-resonance orbit is its subharmonic of order 2 (OrbitSettings::subharmonic = 2).
// Written once over the scalar type: AutoDiffVectorField gives the exact Jacobian (the
// quadratic damping is C^1: its derivative 2 c2 |p| is continuous).

#include <cmath>
#include <optional>

#include "cont/core/autodiff_vector_field.hpp"
#include "ship/models/roll_1dof_coefficients.hpp"
#include "ship/waves/regular_wave.hpp"

namespace ship {

/// The parameter list shared by Roll1Dof, Roll1DofSlowForm and Roll1DofAveraged (same names and
/// order, so one parameter vector drives all three), defaults from `c` at tuning 1.
cont::Parameters roll_parameters(const RollCoefficients& c);

class Roll1Dof : public cont::AutoDiffVectorField<Roll1Dof> {
 public:
  enum Index { kRoll = 0, kRollRate = 1 };
  enum ParameterIndex {
    kTuning = 0,
    kGmVariation = 1,
    kGzCubic = 2,
    kDamping = 3,
    kQuadraticDamping = 4,
    kRollExcitation = 5,
    kNaturalFrequency = 6
  };

  explicit Roll1Dof(const RollCoefficients& coefficients);

  std::string name() const override { return "roll-1dof"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return parameters_; }
  std::vector<std::string> state_names() const override { return {"phi", "phi_dot"}; }
  std::optional<double> forcing_period(const cont::Vec& p) const override {
    return kPi / (p[kTuning] * p[kNaturalFrequency]);
  }

  template <class S>
  void evaluate(double t, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::abs;
    using std::cos;
    using std::sin;
    const S& omega = p[kNaturalFrequency];
    const S phase = 2.0 * p[kTuning] * omega * t;  // w_e t
    const S w2 = omega * omega;
    const S& phi = x[kRoll];
    const S& rate = x[kRollRate];
    f[kRoll] = rate;
    f[kRollRate] = -2.0 * p[kDamping] * rate - p[kQuadraticDamping] * rate * abs(rate) -
                   w2 * (1.0 + p[kGmVariation] * cos(phase)) * phi -
                   w2 * p[kGzCubic] * phi * phi * phi + w2 * p[kRollExcitation] * sin(phase);
  }

  const RollCoefficients& coefficients() const { return coefficients_; }

 private:
  RollCoefficients coefficients_;
  cont::Parameters parameters_;
};

}  // namespace ship
