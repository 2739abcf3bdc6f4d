#include "cont/connection/threshold_bracket.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"

namespace cont {

namespace {

constexpr const char* kThresholdBracket = "threshold bracket";

std::string describe(const GapSample& s) {
  std::ostringstream os;
  os.precision(15);
  os << s.parameter << " (" << (s.outcome.empty() ? "side " + std::to_string(s.side) : s.outcome)
     << ")";
  return os.str();
}

}  // namespace

double ThresholdBracket::estimate() const {
  const double fa = at_lo.gap, fb = at_hi.gap;
  if (!(fa != fb) || !std::isfinite(fa) || !std::isfinite(fb)) return 0.5 * (lo + hi);
  const double x = (fb * lo - fa * hi) / (fb - fa);
  return (x >= lo && x <= hi) ? x : 0.5 * (lo + hi);
}

ThresholdBracket bracket_threshold(const std::function<GapSample(double)>& gap, double lo,
                                   double hi, const BracketSettings& settings) {
  if (!(lo < hi)) throw InputError(kThresholdBracket, "interval", "needs lo < hi");
  if (!(settings.tolerance > 0)) throw InputError(kThresholdBracket, "tolerance", "must be > 0");
  ThresholdBracket b;
  auto sample = [&](double q) {
    GapSample s = gap(q);
    s.parameter = q;
    ++b.evaluations;
    b.history.push_back(s);
    if (s.side == 0)
      throw NumericalError(kThresholdBracket,
                           "the outcome at " + describe(s) +
                               " is undecided; grow the manifold longer or add a fate");
    if (s.gap != 0.0 && std::signbit(s.gap) != (s.side < 0)) s.gap = -s.gap;  // sign = side
    return s;
  };
  b.lo = lo;
  b.hi = hi;
  b.at_lo = sample(lo);
  b.at_hi = sample(hi);
  if (b.at_lo.side == b.at_hi.side)
    throw InputError(kThresholdBracket, "interval",
                     "both ends give the same outcome: " + describe(b.at_lo) + " and " +
                         describe(b.at_hi) + "; the threshold is not bracketed");
  if (b.at_lo.gap == 0.0) {
    b.hi = b.lo;
    b.at_hi = b.at_lo;
    return b;
  }
  if (b.at_hi.gap == 0.0) {
    b.lo = b.hi;
    b.at_lo = b.at_hi;
    return b;
  }
  double fa = b.at_lo.gap, fb = b.at_hi.gap;  // Illinois-modified end values
  int retained = 0;                           // +1: lo retained last step, -1: hi retained
  double width_two_ago = 2 * (hi - lo), width_one_ago = 2 * (hi - lo);
  while (b.width() > settings.tolerance) {
    if (b.evaluations >= settings.max_evaluations) {
      std::ostringstream os;
      os.precision(15);
      os << "evaluation budget of " << settings.max_evaluations << " exhausted with the bracket ["
         << b.lo << ", " << b.hi << "] (width " << b.width() << ", tolerance " << settings.tolerance
         << ")";
      throw NumericalError(kThresholdBracket, os.str());
    }
    const double w = b.width();
    double q = (fb * b.lo - fa * b.hi) / (fb - fa);
    const bool slow = w > 0.5 * width_two_ago;
    if (slow || !(q > b.lo && q < b.hi)) q = 0.5 * (b.lo + b.hi);
    // Never sample closer to an end than half the tolerance: a secant point next to an end is
    // then either confirmed by a bracket of width tolerance / 2, or refuted, after which the
    // Illinois halving (or the bisection safeguard) moves the next point inside.
    q = std::clamp(q, b.lo + 0.5 * std::min(0.5 * w, settings.tolerance),
                   b.hi - 0.5 * std::min(0.5 * w, settings.tolerance));
    const GapSample s = sample(q);
    if (s.gap == 0.0) {
      b.lo = b.hi = q;
      b.at_lo = b.at_hi = s;
      return b;
    }
    if (s.side == b.at_lo.side) {
      b.lo = q;
      b.at_lo = s;
      fa = s.gap;
      if (retained == -1) fb *= 0.5;  // hi retained twice in a row
      retained = -1;
    } else {
      b.hi = q;
      b.at_hi = s;
      fb = s.gap;
      if (retained == +1) fa *= 0.5;
      retained = +1;
    }
    width_two_ago = width_one_ago;
    width_one_ago = w;
  }
  return b;
}

}  // namespace cont
