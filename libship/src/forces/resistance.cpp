#include "ship/forces/resistance.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace ship {

double Resistance::derivative(double u) const {
  double value = 0.0;
  for (int i = degree(); i >= 1; --i) value = value * u + i * r_[static_cast<std::size_t>(i)];
  return value;
}

namespace {

// Monomial coefficients in u of T_0 .. T_n evaluated at x = 2u/u_max - 1, by the recurrence
// T_{k+1} = 2x T_k - T_{k-1}.
std::vector<std::vector<double>> chebyshev_in_speed(int n, double u_max) {
  std::vector<std::vector<double>> t(static_cast<std::size_t>(n) + 1,
                                     std::vector<double>(static_cast<std::size_t>(n) + 1, 0.0));
  t[0][0] = 1.0;
  if (n >= 1) {
    t[1][0] = -1.0;
    t[1][1] = 2.0 / u_max;
  }
  for (int k = 1; k < n; ++k) {
    const auto& a = t[static_cast<std::size_t>(k)];
    const auto& b = t[static_cast<std::size_t>(k) - 1];
    auto& c = t[static_cast<std::size_t>(k) + 1];
    for (int i = 0; i <= k; ++i) {
      const auto si = static_cast<std::size_t>(i);
      c[si] += -2.0 * a[si] - b[si];
      c[si + 1] += 4.0 / u_max * a[si];
    }
  }
  return t;
}

}  // namespace

ResistanceFit fit_resistance_polynomial(const std::function<double(double)>& curve,
                                        double speed_min, double speed_max, int degree,
                                        int samples) {
  const int terms = degree - 1;  // R/u^2 = sum_{k=0}^{degree-2} c_k T_k(x)
  Eigen::MatrixXd a(samples, terms);
  Eigen::VectorXd b(samples), u(samples), r(samples);
  for (int s = 0; s < samples; ++s) {
    u[s] = speed_max * (s + 1) / samples;
    r[s] = curve(u[s]);
    const double w = u[s] * u[s] / r[s];  // relative weight 1/R times the factor u^2
    const double x = 2.0 * u[s] / speed_max - 1.0;
    double t_before = 0.0, t_k = 1.0;  // T_{k-1}, T_k
    for (int k = 0; k < terms; ++k) {
      a(s, k) = w * t_k;
      const double t_next = k == 0 ? x : 2.0 * x * t_k - t_before;
      t_before = t_k;
      t_k = t_next;
    }
    b[s] = 1.0;  // w * R/u^2
  }
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(b);
  const auto t = chebyshev_in_speed(terms - 1, speed_max);
  std::vector<double> coefficients(static_cast<std::size_t>(degree) + 1, 0.0);
  for (int k = 0; k < terms; ++k)
    for (int i = 0; i <= k; ++i)
      coefficients[static_cast<std::size_t>(i) + 2] +=
          c[k] * t[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  ResistanceFit fit{Resistance(coefficients), speed_min, speed_max, 0.0, degree};
  for (int s = 0; s < samples; ++s)
    if (u[s] >= speed_min)
      fit.max_relative_error =
          std::max(fit.max_relative_error, std::abs(fit.polynomial(u[s]) - r[s]) / r[s]);
  return fit;
}

bool positive_and_increasing(const Resistance& resistance, double speed_max) {
  constexpr int kSteps = 200;
  double previous = 0.0;
  for (int i = 1; i <= kSteps; ++i) {
    const double value = resistance(speed_max * i / kSteps);
    if (!(value > 0.0) || !(value > previous)) return false;
    previous = value;
  }
  return true;
}

std::optional<ResistanceFit> fit_resistance_lowest_degree(
    const std::function<double(double)>& curve, double speed_min, double speed_max,
    double tolerance, int min_degree, int max_degree) {
  std::optional<ResistanceFit> best;
  for (int degree = min_degree; degree <= max_degree; ++degree) {
    ResistanceFit fit = fit_resistance_polynomial(curve, speed_min, speed_max, degree);
    if (!positive_and_increasing(fit.polynomial, speed_max)) continue;
    if (fit.max_relative_error <= tolerance) return fit;
    if (!best || fit.max_relative_error < best->max_relative_error) best = std::move(fit);
  }
  return best;
}

}  // namespace ship
