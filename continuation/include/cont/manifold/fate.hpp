#pragma once
// Where a branch of a one-dimensional manifold goes: fates decided by events the caller supplies
// (COCO-style: the criteria are passed to the algorithm, never baked into the model).
//
// A FateEvent is a scalar function g(x) whose zero (in the given direction, along the growth)
// ends the growth with its fate (terminal) or is recorded as a passage and the growth goes on
// (non-terminal: e.g. passing through the neighbourhood of a saddle on the way to the final
// fate). A ReturnSection detects the approach to a periodic orbit from the return map on a
// section. Each fate carries a `side` (+1, -1, or 0 = undecided), the sign that a connection gap
// takes when the growth ends there (connection/threshold_bracket.hpp): e.g. -1 for "captured by
// the surf-riding equilibrium", +1 for "overtaken: approached the periodic motion".
//
// Distances are scaled: |y|_s = sqrt(sum_i (y_i / scale_i)^2).

#include <functional>
#include <string>
#include <vector>

#include "cont/core/vector_field.hpp"
#include "cont/integrate/events.hpp"

namespace cont {

enum class ManifoldFate {
  ReachedSaddle,            // entered a neighbourhood of a given saddle (or of a shifted copy)
  ConvergedToEquilibrium,   // entered a neighbourhood of a stable equilibrium
  ApproachedPeriodicOrbit,  // return map on a section converged
  CrossedBoundary,          // left the region of interest (e.g. |phi| > phi_max: capsize)
  ArclengthLimit,           // grown to the requested arclength
  TimeLimit,                // ran out of time
  IntegrationFailed,        // the integrator gave up (step budget, blow-up)
};

std::string to_string(ManifoldFate fate);  // "reached saddle", "converged to equilibrium", ...

struct FateEvent {
  ManifoldFate fate = ManifoldFate::CrossedBoundary;
  std::string name;
  std::function<double(const Vec& x)> g;  // continuous in x
  EventDirection direction = EventDirection::Falling;
  bool terminal = true;
  int side = 0;
};

/// Periodic-orbit detection: the crossings x_k of the section g(x) = 0 (in `direction`) define
/// the return map; with d_k = |x_k - x_{k-1}|_s (periodic coordinates reduced, so a rotation
/// returns to the "same" point) and the contraction estimate q = d_k / d_{k-1}, the orbit is
/// taken as reached when the distance to the fixed point, estimated q d_k / (1 - q) (Aitken),
/// is below `tolerance` (and q < 1).
struct ReturnSection {
  std::string name = "periodic orbit";
  std::function<double(const Vec& x)> g;
  EventDirection direction = EventDirection::Rising;
  double tolerance = 1e-6;
  int side = 0;
  int max_crossings = 1000;  // give up (fate TimeLimit) after this many returns
};

/// Scaled distance |x - y|_s; with `periodic` coordinates the distance on the cylinder (each
/// periodic component of x - y reduced to [-period/2, period/2)): continuous everywhere.
double scaled_distance(const Vec& x, const Vec& y, const Vec& scale,
                       const std::vector<PeriodicCoordinate>& periodic = {});

/// Entering the ball |x - saddle|_s < radius of a saddle given as a point of the lift (e.g. the
/// source saddle shifted by one period: no reduction modulo periods, so the source itself does
/// not count). Both directions are reported: entering (falling) and leaving (rising) are the
/// passage that the connection gap measures; `terminal` ends the growth on entry.
FateEvent reached_saddle(std::string name, Vec saddle, double radius, Vec scale,
                         bool terminal = false, int side = 0);

/// Entering the ball of radius `radius` around a stable equilibrium, measured on the cylinder
/// (every lift of the equilibrium counts). Terminal.
FateEvent converged_to_equilibrium(std::string name, Vec equilibrium, double radius, Vec scale,
                                   std::vector<PeriodicCoordinate> periodic, int side);

/// Crossing into g(x) > 0 (e.g. g = |phi| - phi_max). Terminal.
FateEvent crossed_boundary(std::string name, std::function<double(const Vec& x)> g, int side);

/// The section x_i = value (mod period if i is a periodic coordinate), crossed with x_i
/// increasing (direction Rising) or decreasing (Falling). For a periodic coordinate
/// g = sin(2 pi (x_i - value) / period), whose rising zeros are exactly x_i = value + k period
/// crossed upwards.
ReturnSection coordinate_section(int component, double value, EventDirection direction,
                                 const std::vector<PeriodicCoordinate>& periodic, double tolerance,
                                 int side);

}  // namespace cont
