#include "ship/waves/dispersion.hpp"

#include <cmath>
#include <stdexcept>

#include "ship/waves/regular_wave.hpp"

namespace ship {

double dispersion_frequency(double k, double h) {
  if (std::isinf(h)) return std::sqrt(kGravity * k);
  return std::sqrt(kGravity * k * std::tanh(k * h));
}

double dispersion_wave_number(double omega, double h) {
  if (!(omega > 0.0) || !(h > 0.0))
    throw std::invalid_argument("dispersion: need a positive frequency and depth");
  const double k0 = omega * omega / kGravity;
  if (std::isinf(h) || k0 * h > 40.0) return k0;  // tanh(k h) = 1 to rounding
  const double x = omega * std::sqrt(h / kGravity);
  double k = k0 * std::pow(1.0 / std::tanh(std::pow(x, 1.5)), 2.0 / 3.0);
  for (int it = 0; it < 30; ++it) {
    // f(k) = g k tanh(k h) - omega^2, f' = g tanh(k h) + g k h / cosh^2(k h)
    const double t = std::tanh(k * h), c = std::cosh(k * h);
    const double f = kGravity * k * t - omega * omega;
    const double df = kGravity * (t + k * h / (c * c));
    const double step = f / df;
    k -= step;
    if (std::abs(step) <= 1e-15 * k) break;
  }
  return k;
}

double group_velocity(double k, double h) {
  const double omega = dispersion_frequency(k, h);
  if (std::isinf(h) || k * h > 40.0) return 0.5 * omega / k;
  return 0.5 * omega / k * (1.0 + 2.0 * k * h / std::sinh(2.0 * k * h));
}

}  // namespace ship
