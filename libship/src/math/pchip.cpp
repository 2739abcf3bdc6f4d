#include "ship/math/pchip.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ship {

namespace {
double sign(double v) {
  return (v > 0.0) - (v < 0.0);
}

// Moler's shape-preserving end slope from the first two intervals (h0, del0), (h1, del1).
double end_slope(double h0, double h1, double del0, double del1) {
  double d = ((2.0 * h0 + h1) * del0 - h0 * del1) / (h0 + h1);
  if (sign(d) != sign(del0))
    d = 0.0;
  else if (sign(del0) != sign(del1) && std::abs(d) > std::abs(3.0 * del0))
    d = 3.0 * del0;
  return d;
}
}  // namespace

Pchip::Pchip(std::vector<double> x, std::vector<double> y) : x_(std::move(x)), y_(std::move(y)) {
  const std::size_t n = x_.size();
  if (n < 2 || y_.size() != n) throw std::invalid_argument("Pchip: need >= 2 nodes and values");
  for (std::size_t i = 1; i < n; ++i)
    if (!(x_[i] > x_[i - 1])) throw std::invalid_argument("Pchip: nodes must increase strictly");
  std::vector<double> h(n - 1), del(n - 1);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    h[i] = x_[i + 1] - x_[i];
    del[i] = (y_[i + 1] - y_[i]) / h[i];
  }
  d_.assign(n, 0.0);
  if (n == 2) {
    d_[0] = d_[1] = del[0];
    return;
  }
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (del[k - 1] * del[k] <= 0.0) continue;  // local extremum or flat: zero slope
    const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
    d_[k] = (w1 + w2) / (w1 / del[k - 1] + w2 / del[k]);
  }
  d_[0] = end_slope(h[0], h[1], del[0], del[1]);
  d_[n - 1] = end_slope(h[n - 2], h[n - 3], del[n - 2], del[n - 3]);
}

std::size_t Pchip::interval(double t) const {
  const auto it = std::upper_bound(x_.begin() + 1, x_.end() - 1, t);
  return static_cast<std::size_t>(it - x_.begin()) - 1;
}

double Pchip::operator()(double t) const {
  const std::size_t i = interval(t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h;
  const double s2 = s * s, s3 = s2 * s;
  return (2 * s3 - 3 * s2 + 1) * y_[i] + (s3 - 2 * s2 + s) * h * d_[i] +
         (-2 * s3 + 3 * s2) * y_[i + 1] + (s3 - s2) * h * d_[i + 1];
}

double Pchip::derivative(double t) const {
  const std::size_t i = interval(t);
  const double h = x_[i + 1] - x_[i], s = (t - x_[i]) / h;
  const double s2 = s * s;
  return ((6 * s2 - 6 * s) * y_[i] + (-6 * s2 + 6 * s) * y_[i + 1]) / h +
         (3 * s2 - 4 * s + 1) * d_[i] + (3 * s2 - 2 * s) * d_[i + 1];
}

}  // namespace ship
