#include "ship/hydrostatics/ship_hydrostatics.hpp"

#include <cmath>

namespace ship {

ShipHydrostatics::ShipHydrostatics(const Ship& ship, const HullIntegratorOptions& options,
                                   const EquilibriumOptions& equilibrium)
    : integrator_(ship.geometry(), ship.water_density(), options),
      loading_(ship.loading()),
      design_(ship.design_attitude()),
      length_(ship.length()),
      options_(equilibrium) {}

FloatingEquilibrium ShipHydrostatics::upright(const WaterSurface& surface) const {
  FloatingEquilibrium calm =
      floating_equilibrium(integrator_, loading_, 0.0, {}, design_, options_);
  if (surface.calm()) return calm;
  return floating_equilibrium(integrator_, loading_, 0.0, surface, calm.attitude, options_);
}

std::vector<RightingLeverPoint> ShipHydrostatics::righting_levers(
    const std::vector<double>& heels, const WaterSurface& surface) const {
  return righting_lever_curve(integrator_, loading_, surface, heels, upright(surface).attitude,
                              options_);
}

double ShipHydrostatics::metacentric_height(const WaterSurface& surface) const {
  return ship::metacentric_height(integrator_, loading_, surface, upright(surface).attitude,
                                  options_);
}

double ShipHydrostatics::xi_g_for_midship_at(double xi_midship, double heading) const {
  return xi_midship + loading_.lcg * std::cos(heading);
}

}  // namespace ship
