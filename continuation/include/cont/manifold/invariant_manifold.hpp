#pragma once
// One-dimensional unstable and stable manifolds of saddle equilibria, grown by the integrator.
//
//   const cont::Saddle s = cont::locate_saddle(field, x_guess, p);
//   cont::ManifoldSettings settings;
//   settings.events = {cont::reached_saddle("next crest", shifted, 1e-3, scale),
//                      cont::converged_to_equilibrium("surf-riding", trough, 1e-3, scale, ...)};
//   const cont::Manifold w = cont::grow_manifold(field, s, settings);   // both branches
//   w.branches[0].points (arclength s, time t, state x), .fate, .end, .passages
//
// Method
// - Seed. Each branch starts at x* +- e v, v the eigenvector of the one unstable (stable)
//   eigenvalue, normalised to |v|_s = 1 in the scaled norm |y|_s = sqrt(sum (y_i/scale_i)^2).
//   The seed distance e comes from the local quadratic error (saddle.hpp): the manifold is
//   x* + e v + e^2 h + O(e^3), so the linear seed lies e^2 |h|_s off it, and
//   e = sqrt(seed_tolerance / |h|_s), clamped to [min_seed_distance, max_seed_distance]. The
//   deviation is transverse to W and is contracted by the flow along W (it lies in the other,
//   attracting directions), so seed_tolerance bounds the error of the whole grown branch up to
//   the integration error.
// - Growth. The unstable manifold is the forward orbit of the seed, the stable manifold the
//   backward orbit (time reversal: the field -f is integrated forward, times are reported as
//   t <= 0). The integrated system is augmented with the arclength, s' = |f(x)|_s, so that s is
//   accurate to the integrator's tolerance, `max_arclength` is a located event, and the output
//   is parametrised by arclength: every point carries s (from the saddle, the seed segment
//   included) and, with output_spacing > 0, the branch is resampled at uniform steps of s on
//   the integrator's dense output.
// - Fates. The growth ends at the first terminal FateEvent (fate.hpp), when a ReturnSection
//   detects the approach to a periodic orbit, at max_arclength, at max_time, or when the
//   integrator fails; the fate, the event point and the passages through non-terminal events
//   (entry and exit times) are returned with the curve.
// Periodic coordinates are not wrapped: the branch is the continuous lift (a rotation advances
// by one period per revolution).

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "cont/integrate/integrator.hpp"
#include "cont/manifold/fate.hpp"
#include "cont/manifold/saddle.hpp"

namespace cont {

enum class ManifoldKind { Unstable, Stable };

struct ManifoldSettings {
  ManifoldKind kind = ManifoldKind::Unstable;
  Vec scale;  // component scales of |y|_s; empty: all 1
  /// Which branches: +1 (seed along +v), -1 (along -v) or 0 (both). The sign of v is fixed by
  /// `orientation` when given (v . orientation > 0), else its largest component is positive.
  int branches = 0;
  Vec orientation;
  double seed_tolerance = 1e-10;  // target deviation e^2 |h|_s of the linear seed
  double min_seed_distance = 1e-9;
  double max_seed_distance = 1e-3;
  double max_arclength = std::numeric_limits<double>::infinity();  // per branch, scaled
  double max_time = 1000.0;                                        // |t| per branch
  double output_spacing = 0.0;  // > 0: resample at uniform arclength steps (else integrator steps)
  IntegratorSettings integrator = default_integrator();
  std::vector<FateEvent> events;
  std::optional<ReturnSection> section;

  /// Tight tolerances (rtol 1e-11, atol 1e-13, Adams: manifolds are non-stiff and long).
  static IntegratorSettings default_integrator();
};

/// A point of a branch: arclength from the saddle, time (0 at the seed; -inf for the saddle
/// itself; t <= 0 on a stable manifold), state.
struct ManifoldPoint {
  double arclength = 0.0;
  double t = 0.0;
  Vec x;
};

/// A non-terminal event on the way: for reached_saddle() the entry into (t_in) and exit from
/// (t_out) the neighbourhood; t_out is NaN while the branch is still inside at its end.
struct FatePassage {
  int event = 0;  // index into ManifoldSettings::events
  std::string name;
  double t_in = std::numeric_limits<double>::quiet_NaN();
  double t_out = std::numeric_limits<double>::quiet_NaN();
  Vec x_in, x_out;
  bool complete() const { return t_out == t_out && t_in == t_in; }
  double duration() const { return std::abs(t_out - t_in); }
};

struct ManifoldBranch {
  int orientation = +1;  // seeded along +v or -v
  std::vector<ManifoldPoint> points;
  ManifoldFate fate = ManifoldFate::TimeLimit;
  std::string fate_name;  // the event's (or section's) name; "arclength limit", "time limit"
  int fate_event = -1;    // index into ManifoldSettings::events, -1 otherwise
  int side = 0;           // the fate's side (fate.hpp); 0 for limits and failures
  ManifoldPoint end;      // where the growth ended (the event point)
  std::vector<FatePassage> passages;
  std::vector<ManifoldPoint> section_crossings;
  IntegratorStatistics statistics;  // summed over the runs of the branch
  std::string message;              // the integrator's error for IntegrationFailed
};

struct Manifold {
  Saddle saddle;
  ManifoldKind kind = ManifoldKind::Unstable;
  EigenDirection direction;  // the eigen-direction used, right vector scaled to |v|_s = 1
  Vec second_order_term;     // h for that v
  double seed_distance = 0.0;
  double seed_error_estimate = 0.0;  // e^2 |h|_s
  std::vector<ManifoldBranch> branches;
};

/// Grows the requested branches. Throws InputError("manifold settings", key, ...) for bad
/// settings, NumericalError("manifold", ...) if the saddle has no one-dimensional manifold of
/// the requested kind. A failing integration does not throw: that branch's fate is
/// IntegrationFailed with what was computed.
Manifold grow_manifold(const VectorField& field, const Saddle& saddle,
                       const ManifoldSettings& settings);

/// The point at arclength s of a branch (linear interpolation between its points).
Vec point_at_arclength(const ManifoldBranch& branch, double s);

}  // namespace cont
