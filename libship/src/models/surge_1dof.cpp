#include "ship/models/surge_1dof.hpp"

#include <cmath>

namespace ship {

Surge1Dof::Surge1Dof(const Ship& ship)
    : length_(ship.length()),
      rho_(ship.water_density()),
      virtual_mass_(ship.mass() + ship.surge_added_mass()),
      sqrt_gl_(std::sqrt(kGravity * ship.length())),
      hull_(ship.hull()),
      resistance_(ship.resistance()),
      thrust_(ship.propeller().thrust_polynomial(ship.water_density())),
      parameters_(
          {{"fn", 0.3, "-", "nominal Froude number of the propeller rate (calm-water speed)"},
           {"lambda_over_l", 1.5, "-", "wavelength over length between perpendiculars"},
           {"steepness", 0.05, "-", "wave steepness H / lambda"}}) {}

RegularWave Surge1Dof::wave(const cont::Vec& p) const {
  return RegularWave::from_ratios(length_, p[kLambdaOverL], p[kSteepness]);
}

double Surge1Dof::surge_force_amplitude_at(const cont::Vec& p) const {
  const RegularWave w = wave(p);
  return surge_force_amplitude(hull_, rho_, w.wave_number(), w.height);
}

double Surge1Dof::propeller_rate(const cont::Vec& p) const {
  return propeller_rate_for_speed(thrust_, resistance_, p[kFn] * sqrt_gl_);
}

std::vector<cont::Vec> Surge1Dof::surf_riding_equilibria(const cont::Vec& p) const {
  const double c = celerity(p);
  const double n = propeller_rate(p);
  const double f = surge_force_amplitude_at(p);
  const double s = (thrust_(c, n) - resistance_(c)) / f;
  if (!(std::abs(s) <= 1.0)) return {};
  const double trough = std::asin(s) / (2.0 * kPi);  // in [-1/4, 1/4]
  double crest = 0.5 - trough;                       // in [1/4, 3/4]
  if (crest > 0.5) crest -= 1.0;                     // into (-1/2, 1/2]
  cont::Vec a(2), b(2);
  a << trough, c;
  b << crest, c;
  return {a, b};
}

}  // namespace ship

template class cont::AutoDiffVectorField<ship::Surge1Dof>;
