#pragma once
// The surf-riding threshold the way it is found by time-domain simulation (issue 4 sec. 3: the
// brute-force reference the exact method is compared against; it is not meant to be fast).
//
// For a trial nominal Froude number Fn the surge equation (ship::Surge1Dof) is integrated from an
// overtaken initial state, the ship at the position of the crest-side equilibrium with its
// calm-water speed u0(Fn) < c, and the run is classified: captured (it enters a neighbourhood
// of the trough-side surf-riding equilibrium) or overtaken (passed by many waves without being
// captured). Fn_cr is the boundary, found by bisection on that outcome between the existence
// fold (1 % of Fn_c if the wave holds the ship even without thrust) and the celerity Froude
// number Fn_c.
//
// Why this initial state: below the threshold the periodic surging orbit exists and passes just
// under the crest saddle; the states between it and the saddle's unstable manifold (which then
// ends on the orbit) are attracted to it, so the run is overtaken whenever surging exists and
// c - u0 is below the orbit's speed deficit at the saddle; above the threshold there is no
// surging orbit and every run is captured. The bisection thus converges to the heteroclinic
// threshold (exact_threshold.hpp), to its tolerance.

#include <string>

#include "ship/waves/regular_wave.hpp"

namespace ship {
class Ship;
}

namespace analyses {

struct SimulatedThresholdSettings {
  double tolerance = 1e-6;        // on the width of the Fn bracket
  double max_encounters = 20000;  // give up a run after this time, in wave periods lambda / c
  /// A run is overtaken once this many waves have passed the ship without capturing it. Near
  /// the threshold a captured run is first passed by a few waves (it follows the ghost of the
  /// broken connection, approaching it by a contraction factor per passage), so this must
  /// exceed the transient; 20 passages leave a margin of many orders of magnitude. Near the
  /// threshold each passage of an overtaken run lingers at the saddle (period ~ ln(1/distance)),
  /// hence the generous max_encounters.
  double overtaken_waves = 20;
};

struct SimulatedThreshold {
  double fn_cr = 0.0;                         // midpoint of the final bracket
  double bracket_lo = 0.0, bracket_hi = 0.0;  // Fn bracket, opposite outcomes at its ends
  std::string outcome_lo, outcome_hi;
  double n_cr = 0.0, u_cr = 0.0;  // at fn_cr
  int simulations = 0;
  long steps = 0;  // integrator steps over all simulations
  double fn_existence = 0.0, fn_celerity = 0.0;
  double celerity = 0.0, surge_force_amplitude = 0.0;
  double lambda_over_l = 0.0, steepness = 0.0;
};

/// Throws cont::InputError("wave", ...) for a bad wave and cont::NumericalError("simulated
/// surf-riding threshold", ...) when a run is undecided after max_encounters or the ends of the
/// search give the same outcome. fn_existence is NaN when there is no fold.
SimulatedThreshold simulated_surf_riding_threshold(const ship::Ship& ship,
                                                   const ship::RegularWave& wave,
                                                   const SimulatedThresholdSettings& settings = {});

}  // namespace analyses
