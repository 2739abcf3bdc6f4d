#pragma once
// Shape-preserving piecewise cubic Hermite interpolation (PCHIP): the interpolant is monotone
// wherever the data are and has no overshoot at extrema, which is what hull offsets need (a
// spline through a flat of side or a knuckle rings; PCHIP does not).
//
// Slopes: F.N. Fritsch & J. Butland, "A method for constructing local monotone piecewise cubic
// interpolants", SIAM J. Sci. Stat. Comput. 5 (1984) 300-304: at an interior node the weighted
// harmonic mean of the adjacent secants, zero where they differ in sign; at the ends the
// shape-preserving three-point formula (as in MATLAB's pchip; C. Moler, "Numerical Computing
// with MATLAB", 2004, section 3.4). Linear data are reproduced exactly; two nodes give the chord.

#include <vector>

namespace ship {

class Pchip {
 public:
  Pchip() = default;
  /// Nodes x strictly increasing (at least 2), values y of the same length.
  Pchip(std::vector<double> x, std::vector<double> y);

  /// Value at t; outside [x_front, x_back] the end cubic is extended.
  double operator()(double t) const;
  double derivative(double t) const;
  const std::vector<double>& nodes() const { return x_; }
  const std::vector<double>& values() const { return y_; }
  const std::vector<double>& slopes() const { return d_; }

 private:
  std::size_t interval(double t) const;
  std::vector<double> x_, y_, d_;
};

}  // namespace ship
