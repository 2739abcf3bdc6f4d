#pragma once
// The broaching threshold of the surge-sway-yaw-roll model (seed 002 sec. 5, figs. 9-10): a
// heteroclinic bifurcation in the nominal Froude number. The crest-side surf-riding equilibrium
// (surf_riding_points.hpp) is a saddle with one unstable eigenvalue; of its unstable manifold,
// the branch on which the wave overtakes the ship (xi_G decreasing) runs back over the crest.
// Below the threshold it passes the same saddle one wavelength back and tends to the periodic
// motion of a ship overtaken by the waves; above it the ship is captured on the down-slope of
// the wave: surf-riding at the trough-side equilibrium, or, where that is unstable or the
// autopilot cannot hold the course, broaching (the heading deviates with the rudder saturated)
// and capsize. At the threshold the branch connects the saddle to its shifted copy.
//
// Method (as analyses/surf_riding/exact_threshold.hpp for the surge equation, here in the whole
// 8-dimensional state): the connection is bracketed in Fn between the existence fold and Fn_c
// of the reduced surge balance along the course (surf_riding_range) by the fate of that branch
// (cont::bracket_connection), then solved as a boundary-value problem with projection
// conditions for Fn (cont::connection_threshold). Along a line of courses or steepnesses the
// connecting orbit is continued with Fn free (cont::connection_line).
//
// The fates that decide a side (+1 overtaken, -1 captured):
//   +1  overtaken: xi_G/lambda a quarter wavelength behind the shifted saddle;
//   -1  capsize: |phi| > capsize_roll;
//   -1  broached: |chi - chi_c| > broaching_heading with the autopilot's command beyond the
//       rudder limit (the definition of analyses/simulation/four_dof_run.hpp);
//   -1  captured: the trough-side equilibrium reached (if it is stable);
//   -1  captured (turned back): outside the shifted saddle's neighbourhood, the ship surges
//       forward on the wave again (d xi_G/dt > 0) before reaching it. For the surge equation
//       this is exact (the energy only falls, the branch cannot recross a crest barrier); with
//       the lateral modes it is the same argument for the dominant surge energy. It spares
//       following weakly damped oscillations about the trough point. broaching_manifold() grows
//       the branch without it, to its final fate.

#include <span>
#include <string>
#include <vector>

#include "analyses/broaching/surf_riding_points.hpp"
#include "cont/connection/connecting_orbit.hpp"
#include "cont/manifold/invariant_manifold.hpp"

namespace ship {
class FourDof;
}

namespace analyses {

struct BroachingSettings {
  double bracket_tolerance = 1e-9;  // on the width of the Fn bracket
  double endpoint_distance = 1e-5;  // of the BVP's ends from the saddles (scaled norm)
  /// A continued connecting orbit is accepted if its Fn lies within this of the certifying
  /// bracket (its truncation error: the roll mode is weakly damped).
  double bvp_tolerance = 1e-6;
  /// > 0: off chi_c = 0 the continued orbit is certified by the fates at its Fn +- this radius
  /// only (two manifolds when they differ; else the window widens tenfold and is bisected to
  /// twice the radius): the bracket then has width 2 certificate_radius and proves the
  /// threshold within it, instead of being refined to bracket_tolerance. Must be
  /// <= bvp_tolerance / 2 to certify the BVP's value to bvp_tolerance.
  double certificate_radius = 0.0;
  /// false: off chi_c = 0 the continued orbit's Fn is returned without the certifying bracket
  /// (bracket_lo = bracket_hi = NaN; for searches over many conditions).
  bool certify = true;
  double capsize_roll = 0.5 * 3.14159265358979;                // phi_max [rad]
  double broaching_heading = 30.0 * 3.14159265358979 / 180.0;  // [rad]
};

struct BroachingThreshold {
  /// The critical nominal Froude number: the BVP's value if it converged (bvp), else the
  /// secant estimate inside the bracket (bvp_failure says why).
  double fn_cr = 0.0;
  double bracket_lo = 0.0, bracket_hi = 0.0;  // certified by the manifold's fates (NaN on a line)
  std::string fate_lo, fate_hi;
  int manifolds = 0;             // grown for the bracket
  double truncation_time = 0.0;  // T of the BVP [s]
  bool bvp = false;
  std::string bvp_failure;
  double bvp_bracket_distance = 0.0;             // of the BVP's Fn from the bracket (0: inside)
  double fn_existence = 0.0, fn_celerity = 0.0;  // the search range (surf_riding_range)
  double course = 0.0, steepness = 0.0, lambda_over_l = 0.0;
  /// The connecting orbit (state as FourDof, time in s); after a certification that failed
  /// (bvp false) the continued orbit that missed the bracket, else empty when bvp is false.
  cont::ConnectingOrbit orbit;
};

/// The distance scales of the state (xi_G/lambda, u, v, chi, r, phi, p[, delta]): 1, c, c, 1 rad,
/// c/L, 1 rad, c/L, 1 rad.
cont::Vec broaching_state_scale(const ship::FourDof& model);

/// The model's default parameters with the nominal Froude number, autopilot course [rad] and
/// steepness H/lambda set.
cont::Vec four_dof_parameters(const ship::FourDof& model, double fn, double course,
                              double steepness);

/// The threshold at autopilot course chi_c [rad] and steepness H/lambda (the model's lambda/L).
/// Throws cont::InputError for a bad course or steepness, cont::NumericalError("broaching
/// threshold", ...) if the search range is empty or the same fate is found at both ends. A
/// failing BVP does not throw: the bracket stands (bvp = false).
BroachingThreshold broaching_threshold(const ship::FourDof& model, double course, double steepness,
                                       const BroachingSettings& settings = {});

/// The threshold at chi_c = course continued from a computed one of the same model and
/// steepness (`symmetric`, typically broaching_threshold at chi_c = 0, kept across many
/// courses), certified as above (settings.certify). Bracket and BVP from scratch if `symmetric`
/// has no orbit or the continuation fails.
BroachingThreshold broaching_threshold_from(const ship::FourDof& model,
                                            const BroachingThreshold& symmetric, double course,
                                            const BroachingSettings& settings = {});

/// Thresholds along a line: first the bracket and BVP at (courses[0], steepness[0]), then the
/// connecting orbit continued through the other cases (exactly one of the two spans has more
/// than one value); where the BVP fails at the first case, every case is bracketed instead.
/// Failed cases (and, when continuing, the rest of the line after them) are NaN and counted
/// in *failures.
std::vector<BroachingThreshold> broaching_threshold_line(const ship::FourDof& model,
                                                         std::span<const double> courses,
                                                         std::span<const double> steepness,
                                                         std::size_t* failures = nullptr,
                                                         const BroachingSettings& settings = {});

/// The threshold curve in (H/lambda, Fn) at one course by pseudo-arclength: the connecting orbit
/// of broaching_threshold at (course, steepness_from) continued with the steepness and Fn both
/// free (cont::continue_connection) towards steepness_to, through folds in either. `at` lists
/// steepnesses where the curve's Fn is located exactly (events). The orbit's truncation time
/// stays that of the start (no check of it against the roll mode's slow decay: see the .cpp).
struct BroachingThresholdCurve {
  /// At steepness_from. start.bvp false: its continued orbit lay farther than bvp_tolerance from
  /// the certifying bracket (start.bvp_bracket_distance), and the curve carries that error.
  BroachingThreshold start;
  std::vector<double> steepness, fn_cr;               // the traced points, in order
  std::vector<double> located_steepness, located_fn;  // at the requested `at` values
  std::string stop_reason;
  bool failed = false;
};
BroachingThresholdCurve broaching_threshold_curve(const ship::FourDof& model, double course,
                                                  double steepness_from, double steepness_to,
                                                  std::span<const double> at = {},
                                                  const BroachingSettings& settings = {});

/// The overtaken branch of the crest saddle's unstable manifold at p, grown to its final fate:
/// capsize, broached, captured at the trough-side equilibrium (if stable), the periodic
/// motion approached (return map on a section one wavelength back, Aitken estimate below
/// 1e-6), or `max_waves` waves passed / `max_time` [s]. For the manifold plots.
cont::Manifold broaching_manifold(const ship::FourDof& model, const cont::Vec& p,
                                  const BroachingSettings& settings, double max_time,
                                  double output_spacing = 0.0);

}  // namespace analyses
