#pragma once
// Periodic cubic B-spline interpolation on uniform grids, in one and two variables: the C2
// tables behind GZ(phi; xi_G/lambda), Froude-Krylov coefficients over the heading and other
// quantities that vector fields evaluate millions of times. Building solves the circulant
// collocation systems (c_{i-1} + 4 c_i + c_{i+1})/6 = f_i once; evaluating costs 4 (1-D) or
// 16 (2-D) coefficients times the cubic B-spline weights.
//
// Evaluation is a template over the scalar type: with an Eigen::AutoDiffScalar argument the
// derivatives are exact derivatives of the interpolant (the cell index is taken from the value;
// the interpolant is C2 across cells, so the derivatives are continuous). Interpolation error
// O(h^4) for smooth periodic data (de Boor, "A Practical Guide to Splines", 1978, ch. IV).

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "ship/detail/scalar.hpp"

namespace ship {

namespace detail {
/// Uniform cubic B-spline weights of the four coefficients c_{i-1}, c_i, c_{i+1}, c_{i+2} at the
/// local coordinate u in [0, 1) of cell i.
template <class S>
void cubic_bspline_weights(const S& u, S w[4]) {
  const S u2 = u * u, u3 = u2 * u, v = 1.0 - u;
  w[0] = v * v * v / 6.0;
  w[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
  w[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
  w[3] = u3 / 6.0;
}

/// Cell index (modulo n) and local coordinate of s = (t - origin)/spacing.
template <class S>
int periodic_cell(const S& s, int n, S& u) {
  const double fl = std::floor(scalar_value(s));
  u = s - fl;
  long long i = static_cast<long long>(fl) % n;
  if (i < 0) i += n;
  return static_cast<int>(i);
}

/// Solves the periodic collocation system along the rows of f (each column is one data set).
Eigen::MatrixXd periodic_bspline_coefficients(const Eigen::MatrixXd& f);
}  // namespace detail

class PeriodicCubicSpline {
 public:
  PeriodicCubicSpline() = default;
  /// Values f_i at t_i = origin + i period / n, i = 0..n-1 (n >= 3); f(t + period) = f(t).
  PeriodicCubicSpline(double origin, double period, std::vector<double> values);

  template <class S>
  S operator()(const S& t) const {
    const S s = (t - origin_) / spacing_;
    S u;
    const int i = detail::periodic_cell(s, n_, u);
    S w[4];
    detail::cubic_bspline_weights(u, w);
    S value = w[0] * c_[(i + n_ - 1) % n_];
    for (int a = 1; a < 4; ++a) value += w[a] * c_[(i + a - 1) % n_];
    return value;
  }
  double derivative(double t) const;
  int size() const { return n_; }
  double period() const { return spacing_ * n_; }

 private:
  double origin_ = 0.0, spacing_ = 1.0;
  int n_ = 0;
  std::vector<double> c_;
};

class PeriodicBicubicSpline {
 public:
  PeriodicBicubicSpline() = default;
  /// values(i, j) at (origin1 + i period1/n1, origin2 + j period2/n2), n1, n2 >= 3.
  PeriodicBicubicSpline(double origin1, double period1, double origin2, double period2,
                        const Eigen::MatrixXd& values);

  template <class S>
  S operator()(const S& t1, const S& t2) const {
    S u1, u2;
    const int i = detail::periodic_cell(S((t1 - o1_) / h1_), n1_, u1);
    const int j = detail::periodic_cell(S((t2 - o2_) / h2_), n2_, u2);
    S w1[4], w2[4];
    detail::cubic_bspline_weights(u1, w1);
    detail::cubic_bspline_weights(u2, w2);
    S value(0.0);
    for (int a = 0; a < 4; ++a) {
      const int ia = (i + a - 1 + n1_) % n1_;
      S row(0.0);
      for (int b = 0; b < 4; ++b) row += w2[b] * c_(ia, (j + b - 1 + n2_) % n2_);
      value += w1[a] * row;
    }
    return value;
  }
  int rows() const { return n1_; }
  int cols() const { return n2_; }

 private:
  double o1_ = 0.0, h1_ = 1.0, o2_ = 0.0, h2_ = 1.0;
  int n1_ = 0, n2_ = 0;
  Eigen::MatrixXd c_;
};

}  // namespace ship
