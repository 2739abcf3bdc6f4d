#pragma once
// A certified bracket of a threshold: the parameter value where a signed gap changes sign, by a
// safeguarded root finder.
//
// The gap function returns, for a parameter value q, a sample with a side (+1 or -1: which
// outcome the value gives, e.g. "captured" or "overtaken", decided by an exact classification
// such as the fate of a manifold) and a gap (a continuous signed number with the sign of the
// side that vanishes at the threshold, used only to place the next trial point). The bracket
// [lo, hi] always has samples of opposite sides at its ends: the threshold is certified to lie
// in it whatever the accuracy of the gap's magnitude.
//
// Method: the Illinois variant of regula falsi on the gap (Dowell & Jarratt 1971: the value at
// an end that is retained twice in a row is halved, so the method converges superlinearly even
// at a kink), safeguarded by bisection: if the bracket has not shrunk to half its width over two
// trial points, or the secant point is not inside the bracket, the next trial point is the
// midpoint; no trial point lies closer than tolerance / 2 to an end. The width therefore falls at
// least as fast as bisection's every two evaluations, and the loop ends when hi - lo <= tolerance.

#include <functional>
#include <string>
#include <vector>

namespace cont {

struct GapSample {
  double parameter = 0.0;
  double gap = 0.0;     // sign(gap) = side; 0 only at an exact hit
  int side = 0;         // +1 or -1; 0 = undecided (an error for the root finder)
  std::string outcome;  // e.g. the fate, for reports
};

struct BracketSettings {
  double tolerance = 1e-10;  // on hi - lo (absolute, in the parameter's units)
  int max_evaluations = 200;
};

struct ThresholdBracket {
  double lo = 0.0, hi = 0.0;  // lo < hi (equal after an exact hit)
  GapSample at_lo, at_hi;     // opposite sides
  int evaluations = 0;
  std::vector<GapSample> history;  // every sample, in the order evaluated

  double width() const { return hi - lo; }
  /// The secant estimate inside [lo, hi] from the two end gaps (the midpoint if they are equal).
  double estimate() const;
};

/// Brackets the sign change of `gap` in [lo, hi] to `settings.tolerance`. Throws
/// InputError("threshold bracket", ...) if lo >= hi or the ends are on the same side, and
/// NumericalError("threshold bracket", ...) if a sample is undecided (side 0) or the evaluation
/// budget runs out (the bracket reached so far is in the message).
ThresholdBracket bracket_threshold(const std::function<GapSample(double)>& gap, double lo,
                                   double hi, const BracketSettings& settings = {});

}  // namespace cont
