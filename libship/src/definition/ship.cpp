#include "ship/definition/ship.hpp"

#include <cmath>

#include "cont/core/errors.hpp"
#include "ship/hydrostatics/floating_equilibrium.hpp"

namespace ship {

std::string to_string(Provenance provenance) {
  switch (provenance) {
    case Provenance::Given:
      return "given";
    case Provenance::Derived:
      return "derived";
    case Provenance::Estimated:
      return "estimated";
  }
  return "?";
}

Loading Ship::loading() const {
  if (std::isnan(d_.kg))
    throw cont::InputError(d_.source, "particulars.kg",
                           "missing; hydrostatics need the height of G: give particulars.kg or "
                           "particulars.gm");
  return {mass(), d_.lcg, d_.kg};
}

Attitude Ship::design_attitude() const {
  const Loading g = loading();
  return attitude_from_draughts(g, length(), d_.particulars.draught_aft,
                                d_.particulars.draught_fore);
}

std::optional<double> Ship::manoeuvring_derivative(const std::string& key) const {
  const auto it = d_.dynamics.manoeuvring.find(key);
  if (it == d_.dynamics.manoeuvring.end()) return std::nullopt;
  return it->second;
}

const Coefficient* Ship::find_coefficient(const std::string& key) const {
  for (const auto& c : d_.coefficients)
    if (c.key == key) return &c;
  return nullptr;
}

}  // namespace ship
