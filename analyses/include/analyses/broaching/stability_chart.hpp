#pragma once
// The stability chart of a ship in following and quartering regular waves (seed 002 fig. 9):
// over a grid of autopilot courses chi_c and nominal Froude numbers, at one wavelength and
// steepness, where the ship is overtaken periodically, where surf-riding equilibria exist
// beside the periodic motion, where it is captured into stable surf-riding, and where it
// broaches.
//
// For each course (a column of the grid):
// - the surf-riding equilibria continued in Fn (cont::continue_equilibria, pseudo-arclength,
//   eigenvalues at every point) from the point that exists at the upper end of the range
//   (min(Fn_max, Fn_c) of surf_riding_range; the trough-side point if the autopilot holds it
//   there, else the crest-side one), through the fold and back; if Fn_max > Fn_c also from the
//   trough-side point up. The located fold (LP) bounds the existence of the trough-side point in
//   Fn (off the symmetry plane its existence is limited by the rudder: the wave's yaw moment
//   there must be balanced within the rudder limit); the located Hopf points (HB) and every
//   change of the number of unstable eigenvalues on the trough side are where surf-riding
//   changes stability;
// - the broaching threshold (broaching_threshold.hpp): bracketed and solved at the course of
//   smallest |chi_c|, then continued to the other courses in both directions
//   (cont::connection_line).
// The region of a grid point (chi_c, Fn) then follows from the threshold and the trough-side
// point:
//   overtaken    below the threshold without a stable trough-side equilibrium: the waves
//                overtake the ship periodically from every state;
//   coexistence  below the threshold with a stable trough-side equilibrium: stable surf-riding
//                beside the overtaken periodic motion (which one depends on the initial state);
//   surf-riding  above the threshold with a stable trough-side equilibrium: every state is
//                captured into surf-riding;
//   broaching    above the threshold without one: captured on the down-slope with no stable
//                state to settle in, the heading runs off (and the ship may capsize);
//   undetermined a threshold or branch that could not be computed there.
// With a frozen-rudder variant of the model (ChartSettings::frozen), every trough-side point is
// also checked with the rudder held at its equilibrium angle (the 7-state FourDof of
// RudderMode::Frozen at the same state): frozen_unstable marks the grid points where it is
// then unstable, i.e. kept only by the autopilot's action, no fixed rudder angle holds the ship
// there (seed 002 fig. 9 shades the region where the trough-side point is a saddle for every
// rudder angle; here the check is at the chart's chi_c, whose equilibrium heading differs from
// chi_c by delta / K_P: regions.csv gives that heading and angle, the coordinates of fig. 9).

#include <cstddef>
#include <string>
#include <vector>

#include "analyses/broaching/broaching_threshold.hpp"

namespace analyses {

enum class ChartRegion { Overtaken, Coexistence, SurfRiding, Broaching, Undetermined };
std::string to_string(ChartRegion region);  // "overtaken", "coexistence", ...

struct ChartSettings {
  BroachingSettings broaching;
  bool thresholds = true;  // false: equilibria only (the threshold column is NaN)
  int threads = 1;         // for the equilibrium columns (0: all cores)
  /// The RudderMode::Frozen variant of the same ship and wave, for frozen_unstable (optional).
  const ship::FourDof* frozen = nullptr;
};

/// A change of stability of the trough-side (or crest-side) surf-riding equilibrium.
struct StabilityChange {
  double fn = 0.0;
  std::string type;        // "HB" (Hopf: a complex pair crosses), "real" (a real eigenvalue)
  int unstable_below = 0;  // unstable eigenvalues just below fn and just above
  int unstable_above = 0;
};

struct ChartColumn {
  double course = 0.0;   // chi_c [rad]
  double fn_fold = 0.0;  // fold in Fn of the trough-side point (NaN: none found in the range)
  double fn_celerity = 0.0;
  double fn_broaching = 0.0;  // NaN where not computed
  std::vector<StabilityChange> trough_changes, crest_changes;
  /// The trough-side branch: Fn and the number of unstable eigenvalues at each point.
  std::vector<double> trough_fn;
  std::vector<int> trough_unstable;
  std::vector<int> trough_frozen_unstable;  // with the rudder frozen (empty without a model)
  /// The equilibrium's heading chi and rudder angle delta [rad] at each point: the coordinates
  /// of seed 002 fig. 9 (its frozen-rudder region lies in (chi, Fn); delta = -K_P (chi - chi_c)).
  std::vector<double> trough_heading, trough_rudder;
  std::string failure;  // why something of this column is missing (empty: complete)
  /// Unstable eigenvalues of the trough-side point at fn by the nearest branch point below it
  /// (-1 outside the branch).
  int trough_unstable_at(double fn) const;
  /// The same with the rudder frozen (-1 outside the branch or without the frozen model).
  int trough_frozen_unstable_at(double fn) const;
  /// The equilibrium's heading and rudder angle [rad] at fn (NaN outside the branch).
  double trough_heading_at(double fn) const;
  double trough_rudder_at(double fn) const;
};

struct StabilityChart {
  std::vector<double> courses, froude_numbers;  // the grid
  double lambda_over_l = 0.0, steepness = 0.0;
  std::vector<ChartColumn> columns;               // one per course
  std::vector<std::vector<ChartRegion>> regions;  // [course][Fn]
  /// [course][Fn]: a trough-side point exists there and is unstable with the rudder frozen
  /// (empty without ChartSettings::frozen).
  std::vector<std::vector<bool>> frozen_unstable;
  BroachingThreshold reference;  // the bracketed threshold the others are continued from
  std::size_t threshold_failures = 0;
};

/// The chart on the grid `courses` x `froude_numbers` (both increasing; courses within
/// (-90, 90) deg) at `steepness` (the model's lambda/L). Throws cont::InputError for a bad grid
/// and cont::NumericalError if no column has surf-riding equilibria or the reference threshold
/// fails; columns that fail keep what was computed (their failure says why).
StabilityChart stability_chart(const ship::FourDof& model, const std::vector<double>& courses,
                               const std::vector<double>& froude_numbers, double steepness,
                               const ChartSettings& settings = {});

}  // namespace analyses
