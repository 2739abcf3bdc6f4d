#pragma once
// The documented range of an input value, open or closed at either end: one type for every
// range check of a ship-file key or a command-line flag, so that each check and its message
// ("must lie in (0, 500] m") are written once.

#include <limits>
#include <string>

namespace cont {

struct Interval {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  /// (lo, hi]: a positive quantity with an upper bound.
  static Interval positive(double hi = std::numeric_limits<double>::infinity()) {
    return {0.0, hi, true, hi == std::numeric_limits<double>::infinity()};
  }
  static Interval closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Interval half_open(double lo, double hi) { return {lo, hi, false, true}; }

  /// False for NaN and, at an infinite end, for the infinity itself: inputs are finite.
  bool contains(double v) const;
  /// "(0, 500]", "[0, 1)", "> 0" (no upper bound), ">= 0".
  std::string text() const;
};

/// The shortest text that reads back as `v` ("1.5", "5e-324", "1e+308"): a number in a message as
/// the user typed it.
std::string shortest_text(double v);

}  // namespace cont
