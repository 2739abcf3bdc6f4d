#include "ship/waves/regular_wave.hpp"

#include <cmath>

#include "ship/waves/dispersion.hpp"

namespace ship {

RegularWave RegularWave::from_frequency(double omega, double height, double depth) {
  return {2.0 * kPi / dispersion_wave_number(omega, depth), height, depth};
}

double RegularWave::frequency() const {
  return dispersion_frequency(wave_number(), depth);
}
double RegularWave::celerity() const {
  return frequency() / wave_number();
}
double RegularWave::group_velocity() const {
  return ship::group_velocity(wave_number(), depth);
}
double RegularWave::encounter_frequency(double speed, double heading) const {
  return frequency() - wave_number() * speed * std::cos(heading);
}

double RegularWave::elevation(double xi) const {
  return -amplitude() * std::cos(wave_number() * xi);
}

double RegularWave::dynamic_pressure(double xi, double z, double rho) const {
  const double k = wave_number();
  const double e = deep() || k * depth > 40.0 ? std::exp(-k * z)
                                              : std::cosh(k * (depth - z)) / std::cosh(k * depth);
  return rho * kGravity * elevation(xi) * e;
}

void RegularWave::velocity(double xi, double z, double& u, double& w) const {
  const double k = wave_number(), a = amplitude(), omega = frequency();
  double horizontal, vertical;
  if (deep() || k * depth > 40.0) {
    horizontal = vertical = std::exp(-k * z);
  } else {
    const double s = std::sinh(k * depth);
    horizontal = std::cosh(k * (depth - z)) / s;
    vertical = std::sinh(k * (depth - z)) / s;
  }
  u = -a * omega * horizontal * std::cos(k * xi);
  w = a * omega * vertical * std::sin(k * xi);
}

}  // namespace ship
