#pragma once
// Roll amplitude map over nominal Froude number and heading for one ship in one regular wave
// (chart (c) of `capsize parametric-roll`). Model and assumptions, stated exactly:
//
//  * Speed U = Fn sqrt(g L) (the nominal Froude number taken as the speed in waves: the
//    involuntary speed loss is ignored). Heading chi from the wave direction, 0 = following sea.
//  * Encounter frequency w_e = w_wave - k U cos(chi) (deep water; seed-002 digest 3), tuning
//    nu = |w_e| / (2 omega): a ship overtaking the waves meets them at |w_e|.
//  * GM variation M(chi) proportional to Grim's effective wave (Grim 1961; the least-squares fit
//    of the wave profile along the hull, crest amidships, by a wave of length L): the profile
//    cos(k x cos chi) projected on cos(2 pi x / L) over |x| <= L/2 gives
//      G(a) = 2 a sin(a) / (pi^2 - a^2),   a = k L cos(chi) / 2 = pi (L / lambda) cos(chi),
//    (G(pi) = 1: a wave of the ship's length in a following or head sea), so
//      M(chi) = M_ref |G(a(chi))| / |G(a(0))|,
//    M_ref the GM variation in this wave at chi = 0 (given, or the estimate of
//    ship/models/roll_1dof_coefficients.hpp). M vanishes in beam seas (a = 0).
//  * Amplitude: the largest stable steady state of the averaged equations (4.3)-(4.4) with the
//    ship's damping (linear and quadratic) and cubic restoring (ship::Roll1DofAveraged, closed
//    form). The wave-slope excitation drops out of the averaged equations (seed 002 sec. 4):
//    this is the parametric (low-cycle) resonance amplitude only, not the directly excited roll
//    of quartering and beam seas.
//  * Regime per cell: 0 upright stable and no steady resonance; 1 steady parametric roll (the
//    upright state is unstable); 2 steady parametric roll coexisting with a stable upright state
//    (reached only from a large enough disturbance); 3 upright unstable with no stable steady
//    state (the averaged roll grows without bound: capsize by parametric roll within this model).
//    Amplitude NaN in regime 3, 0 in regime 0.
//  * The upright state's exact stability (Mathieu monodromy, mathieu_monodromy.hpp) is reported
//    beside the averaged one.

#include <vector>

#include "ship/definition/ship.hpp"
#include "ship/models/roll_1dof_coefficients.hpp"

namespace analyses {

/// |G(a(chi))| of the header: Grim's effective wave amplitude over the wave amplitude.
double grim_effective_wave_ratio(double lambda_over_l, double heading);

struct RollAmplitudeMap {
  std::vector<double> froude_number;  // first axis
  std::vector<double> heading;        // second axis [rad]
  // Fields in GridTable layout (cell (i, j) at i * heading.size() + j):
  std::vector<double> encounter_frequency;                                // w_e [rad/s], signed
  std::vector<double> tuning;                                             // nu = |w_e| / (2 omega)
  std::vector<double> gm_variation;                                       // M(chi)
  std::vector<double> amplitude;                                          // [rad]
  std::vector<double> regime;                                             // 0..3 (header)
  std::vector<double> upright_unstable_averaged, upright_unstable_exact;  // 1 / 0
  double lambda_over_l = 0.0, gm_variation_reference = 0.0;
};

/// The map for `ship` with roll coefficients `c` (c.gm_variation = M_ref) in the wave
/// lambda/L. Throws cont::InputError("--lambda-over-l", ...) if G(a(0)) vanishes (lambda = L/2,
/// L/3, ...: the effective wave of a following sea is zero and M_ref means nothing).
RollAmplitudeMap roll_amplitude_map(const ship::Ship& ship, const ship::RollCoefficients& c,
                                    double lambda_over_l, const std::vector<double>& froude_number,
                                    const std::vector<double>& heading);

}  // namespace analyses
