#pragma once
// Calm-water resistance as a polynomial in the ship speed (SGISC Level 2 form):
//   R(u) = sum_i r_i u^i  [N],  u in m/s.
// Templated evaluation (Horner) so that models differentiate through it with AutoDiff.

#include <functional>
#include <optional>
#include <vector>

namespace ship {

class Resistance {
 public:
  Resistance() = default;
  /// r_0, r_1, ... [N s^i / m^i]; at least one coefficient.
  explicit Resistance(std::vector<double> coefficients) : r_(std::move(coefficients)) {}

  template <class S>
  S operator()(const S& u) const {
    S value(0.0);
    for (auto it = r_.rbegin(); it != r_.rend(); ++it) value = value * u + *it;
    return value;
  }
  /// dR/du [N s/m].
  double derivative(double u) const;
  const std::vector<double>& coefficients() const { return r_; }
  int degree() const { return static_cast<int>(r_.size()) - 1; }

 private:
  std::vector<double> r_;
};

/// Result of fitting a resistance curve by a polynomial.
struct ResistanceFit {
  Resistance polynomial;
  double speed_min = 0.0, speed_max = 0.0;  // fit range [m/s]
  double max_relative_error = 0.0;          // max |R_fit - R| / R over the fit range
  int degree = 0;
};

/// Least-squares fit of R(u) = sum_{i=2}^{degree} r_i u^i (r_0 = r_1 = 0: resistance vanishes
/// quadratically at rest) to `curve` sampled at `samples` equally spaced speeds in
/// [speed_max/samples, speed_max], each sample weighted by 1/R so that the relative error is
/// balanced over the range. R/u^2 is written in Chebyshev polynomials of 2u/speed_max - 1, whose
/// columns stay well conditioned at every degree, solved by column-pivoted QR and converted to
/// the r_i. max_relative_error is measured on the samples with u >= speed_min.
ResistanceFit fit_resistance_polynomial(const std::function<double(double)>& curve,
                                        double speed_min, double speed_max, int degree,
                                        int samples = 400);

/// Whether R is positive and increasing on (0, speed_max], tested at 200 equal steps: a
/// resistance that falls with speed gives a calm-water speed that is not unique.
bool positive_and_increasing(const Resistance& resistance, double speed_max);

/// The lowest degree in [min_degree, max_degree] whose fit (fit_resistance_polynomial over
/// [speed_min, speed_max]) is positive and increasing on (0, speed_max] and has a
/// max_relative_error <= tolerance. If no degree meets the tolerance, the positive and increasing
/// fit with the smallest error (the caller warns); nullopt if no degree gives one.
std::optional<ResistanceFit> fit_resistance_lowest_degree(
    const std::function<double(double)>& curve, double speed_min, double speed_max,
    double tolerance, int min_degree, int max_degree);

}  // namespace ship
