#include "ship/forces/roll_damping.hpp"

#include "ship/waves/regular_wave.hpp"

namespace ship {

RollDamping RollDamping::from_extinction(double a, double b, double omega) {
  return {a * omega / kPi, 0.75 * b, omega};
}

double RollDamping::extinction_a() const {
  return kPi * alpha / natural_frequency;
}
double RollDamping::extinction_b() const {
  return beta / 0.75;
}
double RollDamping::decrement(double phi_m) const {
  return extinction_a() * phi_m + extinction_b() * phi_m * phi_m;
}
double RollDamping::equivalent_linear(double phi_m) const {
  return alpha + 4.0 / (3.0 * kPi) * beta * natural_frequency * phi_m;
}

}  // namespace ship
