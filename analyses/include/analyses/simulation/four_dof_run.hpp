#pragma once
// A time-domain run of the surge-sway-yaw-roll model (ship::FourDof) with the exact rudder clamp,
// as free-running model tests and the simulation studies of seed 002 do it, and its outcome.
//
// The rudder: the model must use RudderLimit::Clamp. The clamp switches where the autopilot's
// command crosses +-delta_max; those crossings are terminal events and the integration restarts
// there, so that CVODES never steps across the kink of the field (its error estimate assumes a
// smooth solution).
// Events and classification (in this order of precedence):
//   capsize     |phi| reaches capsize_roll (a terminal event; seed 002 counts |phi| > 90 deg);
//   broaching   at some output time |chi - chi_c| > broaching_heading while the autopilot's
//               command is saturated (|command| >= delta_max): the course cannot be kept even
//               with maximum opposite rudder; never with the yaw fixed
//               (FourDofOptions::yaw_fixed: the restraint holds the heading, a deviation is
//               the start's offset from chi_c, not a loss of course-keeping);
//   surf-riding over the last quarter of the run the ship stays within a quarter wavelength of
//               one place on the wave (xi_G/lambda spans less than 0.25): captured by one wave,
//               at rest on it or oscillating about the surf-riding equilibrium;
//   periodic    over the last quarter at least one wave passes the ship (|change of
//               xi_G/lambda| >= 1): overtaken (or overtaking) periodically;
//   undetermined none of these (the run is too short to tell).

#include <optional>
#include <string>

#include "analyses/simulation/time_series.hpp"
#include "ship/models/four_dof.hpp"

namespace analyses {

enum class FourDofOutcome { Periodic, SurfRiding, Broaching, Capsize, Undetermined };
std::string to_string(FourDofOutcome outcome);  // "periodic", "surf-riding", ...

struct FourDofRunSettings {
  double t_end = 600.0;                                        // [s], the run starts at t = 0
  double dt = 0.25;                                            // output step [s]
  double capsize_roll = 0.5 * 3.14159265358979;                // phi_max [rad]
  double broaching_heading = 30.0 * 3.14159265358979 / 180.0;  // [rad]
  cont::IntegratorSettings integrator;
  int max_restarts = 100000;  // rudder-clamp switches allowed
};

struct FourDofRun {
  TimeSeries series;  // state at the output times (and at the capsize event)
  FourDofOutcome outcome = FourDofOutcome::Undetermined;
  std::optional<double> capsize_time, broaching_time;  // [s]
  int rudder_switches = 0;                             // restarts at the clamp
  double last_quarter_advance = 0.0;  // change of xi_G/lambda over the last quarter of the run
  double last_quarter_span = 0.0;     // max - min of xi_G/lambda there
};

/// Runs `model` (autopilot variant with RudderLimit::Clamp, else InputError) from x0 at p.
/// An integrator failure does not throw: series.failure says why, the outcome is then that of
/// what was computed (capsize and broaching are still detected).
FourDofRun simulate_four_dof(const ship::FourDof& model, const cont::Vec& p, const cont::Vec& x0,
                             const FourDofRunSettings& settings);

/// The same run of a model that extends FourDof: `field`'s first eight states are FourDof's and
/// `manoeuvring` is the FourDof whose autopilot it uses (e.g. ship::SixDof and its
/// manoeuvring()).
FourDofRun simulate_four_dof(const cont::VectorField& field, const ship::FourDof& manoeuvring,
                             const cont::Vec& p, const cont::Vec& x0,
                             const FourDofRunSettings& settings);

}  // namespace analyses
