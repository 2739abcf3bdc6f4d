#pragma once
// The result of a continuation run: plain data, written by analyses/io as CSV + JSON.
//
// A Branch is a curve of solutions in (state, parameters) space: equilibria continued in one
// parameter, or a codimension-one curve (folds, Hopf points) continued in two. Located special
// points are inserted into `points` in arclength order; SpecialPoint::index says where.

#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "cont/core/types.hpp"

namespace cont {

struct Branch;

/// Kinds of special points, with AUTO-style short labels (to_label).
enum class PointType {
  Regular,         // ordinary point
  Start,           // EP  first point
  End,             // EP  last point
  Fold,            // LP  limit point / saddle-node: a real eigenvalue crosses 0, parameter turns
  Hopf,            // HB  a complex pair crosses the imaginary axis
  NeutralSaddle,   // NS  real eigenvalues l, -l (Hopf test function zero without a Hopf point)
  BranchPoint,     // BP  simple branch point: two branches cross
  UserEvent,       // UZ  zero of a user event function
  Cusp,            // CP  on a fold curve: the fold's quadratic coefficient vanishes
  BogdanovTakens,  // BT  double zero eigenvalue (on fold and Hopf curves)
  ZeroHopf,        // ZH  zero and a purely imaginary pair (on fold and Hopf curves)
  PeriodDoubling,  // PD  a Floquet multiplier crosses -1 (flip)
  NeimarkSacker,   // TR  a complex pair of multipliers crosses the unit circle (torus)
};

std::string to_label(
    PointType type);  // "LP", "HB", "BP", "UZ", "CP", "BT", "ZH", "NS", "PD", "TR", "EP", ""
std::string to_name(PointType type);  // "fold", "hopf", "branch point", ...

/// One solution on a branch.
struct Point {
  Vec x;                   // state (equilibrium)
  Vec p;                   // full parameter vector (free parameters at their current values)
  double arclength = 0.0;  // pseudo-arclength s from the start
  CVec eigenvalues;        // of df/dx sorted by decreasing real part (equilibria), or the Floquet
                     // multipliers by decreasing modulus (periodic orbits); empty if not computed
  int unstable = -1;  // eigenvalues with Re > 0, or multipliers with |mu| > 1 (the trivial one
                      // excluded); -1 if not computed
  int newton_iterations = 0;
  double step = 0.0;  // arclength step that produced this point
  Vec extra;          // extended-system unknowns beyond (x, p): e.g. kappa = omega^2 on
                      // a Hopf curve; empty for equilibria
  PointType type = PointType::Regular;

  bool stability_known() const { return unstable >= 0; }
  bool stable() const { return unstable == 0; }
};

/// A located special point.
struct SpecialPoint {
  PointType type = PointType::Regular;
  std::size_t index = 0;               // index of this point in Branch::points
  std::string label;                   // the event's name for UserEvent, else to_label(type)
  std::map<std::string, double> data;  // e.g. "frequency" (Hopf, rad/s), "lyapunov_coefficient",
                                       // test-function values, "location_residual"
  const Point& point(const Branch& branch) const;
};

struct Branch {
  std::string model;  // VectorField::name()
  std::string kind;   // "equilibria", "fold curve", "hopf curve"
  std::vector<std::string> state_names;
  std::vector<std::string> parameter_names;
  std::vector<int> free_parameters;      // indices into Point::p (1 or 2 entries)
  std::vector<std::string> extra_names;  // names of Point::extra
  std::vector<Point> points;
  std::vector<SpecialPoint> special_points;
  std::string stop_reason;                 // "parameter bound p=...", "point budget", ...
  bool failed = false;                     // stopped by a numerical failure (points are kept)
  std::map<std::string, double> settings;  // numerical settings used (tolerances, steps)
  std::vector<std::string> warnings;       // what limits the accuracy of some points

  /// Special points of one type, in branch order.
  std::vector<SpecialPoint> special(PointType type) const;
};

}  // namespace cont
