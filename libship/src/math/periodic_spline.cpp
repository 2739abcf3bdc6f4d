#include "ship/math/periodic_spline.hpp"

#include <stdexcept>

namespace ship {

namespace detail {
Eigen::MatrixXd periodic_bspline_coefficients(const Eigen::MatrixXd& f) {
  const int n = static_cast<int>(f.rows());
  // The circulant matrix has eigenvalues (4 + 2 cos(2 pi j / n))/6 >= 1/3: symmetric positive
  // definite and well conditioned, so a Cholesky factorisation is exact to rounding.
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    a(i, i) += 4.0 / 6.0;
    a(i, (i + 1) % n) += 1.0 / 6.0;
    a(i, (i + n - 1) % n) += 1.0 / 6.0;
  }
  return a.llt().solve(f);
}
}  // namespace detail

PeriodicCubicSpline::PeriodicCubicSpline(double origin, double period, std::vector<double> values)
    : origin_(origin), n_(static_cast<int>(values.size())) {
  if (n_ < 3 || !(period > 0.0))
    throw std::invalid_argument("PeriodicCubicSpline: need >= 3 values and a positive period");
  spacing_ = period / n_;
  const Eigen::Map<const Eigen::VectorXd> f(values.data(), n_);
  const Eigen::VectorXd c = detail::periodic_bspline_coefficients(f);
  c_.assign(c.data(), c.data() + n_);
}

double PeriodicCubicSpline::derivative(double t) const {
  double u;
  const int i = detail::periodic_cell((t - origin_) / spacing_, n_, u);
  const double v = 1.0 - u;
  const double dw[4] = {-0.5 * v * v, 1.5 * u * u - 2.0 * u, -1.5 * u * u + u + 0.5, 0.5 * u * u};
  double d = 0.0;
  for (int a = 0; a < 4; ++a) d += dw[a] * c_[(i + a - 1 + n_) % n_];
  return d / spacing_;
}

PeriodicBicubicSpline::PeriodicBicubicSpline(double origin1, double period1, double origin2,
                                             double period2, const Eigen::MatrixXd& values)
    : o1_(origin1),
      o2_(origin2),
      n1_(static_cast<int>(values.rows())),
      n2_(static_cast<int>(values.cols())) {
  if (n1_ < 3 || n2_ < 3 || !(period1 > 0.0) || !(period2 > 0.0))
    throw std::invalid_argument("PeriodicBicubicSpline: need >= 3 x 3 values, positive periods");
  h1_ = period1 / n1_;
  h2_ = period2 / n2_;
  // Tensor product: solve along the first index, then along the second.
  const Eigen::MatrixXd c1 = detail::periodic_bspline_coefficients(values);
  c_ = detail::periodic_bspline_coefficients(c1.transpose()).transpose();
}

}  // namespace ship
