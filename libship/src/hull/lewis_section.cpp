#include "ship/hull/lewis_section.hpp"

#include <cmath>
#include <complex>

namespace ship {

namespace {
constexpr double kPiL = 3.14159265358979323846;

// (a1, a3) for H0 and sigma; false if the quadratic for a3 has no real root.
bool coefficients(double h0, double sigma, double& a1, double& a3) {
  const double c = (h0 - 1.0) / (h0 + 1.0);
  const double q = 3.0 + 4.0 * sigma / kPiL * (1.0 - c * c) + c * c;
  const double disc = 9.0 - 2.0 * q;
  if (disc < 0.0) return false;
  const double u = (3.0 + std::sqrt(disc)) / q;  // 1 + a3; the root with a3 = 0 at the circle
  a3 = u - 1.0;
  a1 = u * c;
  return true;
}

bool valid(double h0, double sigma, double& a1, double& a3) {
  return coefficients(h0, sigma, a1, a3) && lewis_form_is_valid(a1, a3);
}
}  // namespace

bool lewis_form_is_valid(double a1, double a3) {
  // Zeros of f'(zeta) = 1 - a1/zeta^2 - 3 a3/zeta^4: zeta^2 = (a1 +- sqrt(a1^2 + 12 a3))/2.
  const std::complex<double> root = std::sqrt(std::complex<double>(a1 * a1 + 12.0 * a3, 0.0));
  for (const std::complex<double> w : {(a1 + root) / 2.0, (a1 - root) / 2.0})
    if (std::abs(w) >= 1.0) return false;
  // Ship-like: 0 <= y(theta) <= b and z(theta) <= d, i.e. within the rectangle b x d (forms
  // bulging beyond their breadth or keel are valid maps but not hull sections).
  const double b = 1.0 + a1 + a3, d = 1.0 - a1 + a3;
  for (int i = 0; i <= 256; ++i) {
    const double t = 0.5 * kPiL * i / 256;
    const double y = (1.0 + a1) * std::sin(t) - a3 * std::sin(3.0 * t);
    const double z = (1.0 - a1) * std::cos(t) + a3 * std::cos(3.0 * t);
    if (y < -1e-12 || y > b * (1.0 + 1e-9) || z > d * (1.0 + 1e-9)) return false;
  }
  return true;
}

LewisSection lewis_section(double b, double d, double sigma) {
  LewisSection s;
  s.half_breadth = b;
  s.draught = d;
  s.requested_coefficient = sigma;
  s.area_coefficient = sigma;
  if (!(b > 0.0) || !(d > 0.0)) {
    s.area_coefficient = 0.0;
    return s;
  }
  const double h0 = b / d;
  double a1 = 0.0, a3 = 0.0;
  if (!valid(h0, sigma, a1, a3)) {
    // The ellipse sigma = pi/4 (a3 = 0, a1 = c) is always valid: bisect towards it.
    double good = 0.25 * kPiL, bad = sigma;
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (good + bad);
      double t1, t3;
      (valid(h0, mid, t1, t3) ? good : bad) = mid;
    }
    s.area_coefficient = good;
    s.adjusted = true;
    valid(h0, good, a1, a3);
  }
  s.a1 = a1;
  s.a3 = a3;
  s.scale = b / (1.0 + a1 + a3);
  return s;
}

void LewisSection::contour(int points, std::vector<double>& y, std::vector<double>& depth) const {
  y.resize(static_cast<std::size_t>(points));
  depth.resize(static_cast<std::size_t>(points));
  for (int i = 0; i < points; ++i) {
    const double t = 0.5 * kPiL * i / (points - 1);
    const auto k = static_cast<std::size_t>(i);
    if (scale == 0.0) {
      y[k] = 0.0;
      depth[k] = draught * std::cos(t);
      continue;
    }
    y[k] = std::max(0.0, scale * ((1.0 + a1) * std::sin(t) - a3 * std::sin(3.0 * t)));
    depth[k] = scale * ((1.0 - a1) * std::cos(t) + a3 * std::cos(3.0 * t));
  }
  y.back() = half_breadth;
  depth.back() = 0.0;
  depth.front() = draught;
  y.front() = 0.0;
}

double LewisSection::area() const {
  return 2.0 * half_breadth * draught * area_coefficient;
}

double LewisSection::heave_added_mass(double water_density) const {
  return 0.5 * water_density * kPiL * scale * scale * ((1.0 + a1) * (1.0 + a1) + 3.0 * a3 * a3);
}

double LewisSection::sway_added_mass(double water_density) const {
  return 0.5 * water_density * kPiL * scale * scale * ((1.0 - a1) * (1.0 - a1) + 3.0 * a3 * a3);
}

}  // namespace ship
