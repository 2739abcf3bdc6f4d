#pragma once
// Steady low-cycle-resonance roll amplitude against the tuning nu = w_e / (2 omega) or the GM
// variation M (chart (b) of `capsize parametric-roll`), by two methods side by side:
//
//  averaging    fixed points of ship::Roll1DofAveraged continued with the equilibrium engine
//               (cont::continue_equilibria), started from the closed-form steady states; the
//               amplitude is A = sqrt(a^2 + b^2) (first harmonic of phi), stability from the
//               averaged Jacobian; plus the upright branch a = b = 0 with its branch points (the
//               averaged tongue boundaries);
//  collocation  the exact periodic orbits of ship::Roll1Dof of period 2 T_e (subharmonic 2 of
//               the encounter period) by orthogonal collocation, continued with
//               cont::continue_periodic_orbits from the averaged solution
//               phi = a cos(nu omega t) + b sin(nu omega t); the amplitude is max |phi| over the
//               orbit (also its first harmonic), stability from the Floquet multipliers.
//
// The upright state's exact stability along the parameter comes from the Mathieu monodromy
// (mathieu_monodromy.hpp). Both non-trivial curves end where they meet the upright state (the
// amplitude falls below `min_amplitude`: a pitchfork at a tongue boundary) or at the parameter
// bounds or `max_amplitude` (e.g. where softening restoring lets the roll grow without bound).
// The roll excitation of the parameter vector is used as given (0 in following and head seas).

#include <string>
#include <vector>

#include "cont/branch/branch.hpp"
#include "cont/core/types.hpp"
#include "ship/models/roll_1dof_coefficients.hpp"

namespace analyses {

struct SteadyAmplitudeSettings {
  double parameter_min = 0.8, parameter_max = 1.2;  // range of the free parameter
  double min_amplitude = 2e-3;  // [rad] below it a curve has joined the upright state
  double max_amplitude = 1.4;   // [rad] ~80 deg: stop
  double max_step = 0.02;       // pseudo-arclength step bound (averaged and exact)
  int max_points = 600;         // per run
  int ntst = 40, ncol = 4;      // collocation mesh of the exact orbits
  int scan_points = 41;         // samples of the closed form that seed the averaged curves
  int upright_samples = 401;    // exact upright stability along the parameter
  bool exact = true;            // also the collocation curve
};

/// One curve of steady states, in continuation order.
struct AmplitudeCurve {
  std::string method;                  // "averaging" or "collocation"
  std::vector<double> parameter;       // value of the free parameter
  std::vector<double> amplitude;       // [rad]: A (averaging) or max |phi| (collocation)
  std::vector<double> first_harmonic;  // [rad]: A, or |first Fourier coefficient at nu omega|
  std::vector<int> unstable;           // eigenvalues Re > 0 / multipliers |mu| > 1
  std::vector<std::string> label;      // "LP", "BP", "PD", ... at special points, else ""
  std::string stop_reason;
};

struct SteadyAmplitudeCurves {
  int free_parameter = 0;      // ship::Roll1Dof::ParameterIndex (kTuning or kGmVariation)
  std::string parameter_name;  // "tuning" or "gm_variation"
  cont::Vec parameters;        // the fixed parameters
  std::vector<AmplitudeCurve> averaged, exact;
  AmplitudeCurve upright_averaged;  // a = b = 0, stability and branch points
  std::vector<double> upright_parameter, upright_growth_rate;  // exact, Mathieu monodromy
  std::vector<int> upright_unstable;
  std::vector<std::string> warnings;  // e.g. an exact curve that could not be started
};

/// Curves of steady amplitude against p[free_parameter] over the settings' range, the other
/// parameters fixed at p (a Roll1Dof parameter vector). Throws cont::InputError("parametric
/// roll", ...) for a range outside (0, inf) in tuning or [0, inf) in M.
SteadyAmplitudeCurves steady_amplitude_curves(const ship::RollCoefficients& coefficients,
                                              const cont::Vec& p, int free_parameter,
                                              const SteadyAmplitudeSettings& settings = {});

}  // namespace analyses
