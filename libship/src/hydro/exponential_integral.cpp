#include "ship/hydro/exponential_integral.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ship/math/constants.hpp"

namespace ship {

namespace {

using cd = std::complex<double>;
constexpr double kEulerGamma = 0.57721566490153286061;

// sum_{n>=1} (-w)^n / (n n!), to full precision.
cd series_sum(cd w) {
  cd term = 1.0, sum = 0.0;
  for (int n = 1; n < 500; ++n) {
    term *= -w / static_cast<double>(n);  // (-w)^n / n!
    const cd add = term / static_cast<double>(n);
    sum += add;
    if (std::abs(add) <= 1e-17 * std::abs(sum)) return sum;
  }
  throw std::runtime_error("exponential_integral_e1: the series did not converge");
}

// e^w E1(w) by the continued fraction (modified Lentz; Press et al., Numerical Recipes 3rd ed.,
// sec. 6.3, in the even form w + 1 - 1/(w + 3 - 4/(w + 5 - ...))).
cd scaled_continued_fraction(cd w) {
  constexpr double tiny = 1e-300;
  cd b = w + 1.0;
  cd c = 1.0 / tiny;
  cd d = 1.0 / b;
  cd h = d;
  for (int i = 1; i < 10000; ++i) {
    const double a = -static_cast<double>(i) * i;
    b += 2.0;
    d = 1.0 / (a * d + b);
    c = b + a / c;
    const cd del = c * d;
    h *= del;
    if (std::abs(del - 1.0) < 1e-16) return h;
  }
  throw std::runtime_error("exponential_integral_e1: the continued fraction did not converge");
}

bool use_series(cd w) {
  // The series cancels badly in the right half-plane (alternating terms of size e^{|w|}), where
  // the continued fraction converges fast; the continued fraction converges slowly near the
  // cut, where the series is accurate.
  if (std::abs(w) < 1.0) return true;
  return w.real() < 0.0 && (std::abs(w) < 8.0 || std::abs(std::arg(w)) > 0.75 * kPi);
}

}  // namespace

cd exponential_integral_e1(cd w) {
  if (w == 0.0) return {std::numeric_limits<double>::infinity(), 0.0};
  if (use_series(w)) return -kEulerGamma - std::log(w) - series_sum(w);
  return std::exp(-w) * scaled_continued_fraction(w);
}

cd scaled_e1_plus_log(cd w) {
  if (w == 0.0) return -kEulerGamma;
  if (use_series(w)) {
    // e^w (-gamma - log w - S) + log w = e^w (-gamma - S) + (1 - e^w) log w.
    const cd ew = std::exp(w);
    // 1 - e^w = -expm1(a) + 2 e^a sin^2(b/2) - i e^a sin b, w = a + i b: no cancellation.
    const double ea = std::exp(w.real()), s = std::sin(0.5 * w.imag());
    const cd one_minus_ew(-std::expm1(w.real()) + 2.0 * ea * s * s, -ea * std::sin(w.imag()));
    return ew * (-kEulerGamma - series_sum(w)) + one_minus_ew * std::log(w);
  }
  return scaled_continued_fraction(w) + std::log(w);
}

}  // namespace ship
