#pragma once
// Hydrostatics of a ship definition: its hull up to the deck, water density and loading (mass,
// LCG, KG; definition/ship.hpp), with the design draughts as the first guess of every
// equilibrium. What `capsize ship hydrostatics` and the models use.

#include <vector>

#include "ship/definition/ship.hpp"
#include "ship/hydrostatics/righting_lever.hpp"

namespace ship {

class ShipHydrostatics {
 public:
  /// Throws cont::InputError if the ship file gives neither KG nor GM.
  explicit ShipHydrostatics(const Ship& ship, const HullIntegratorOptions& options = {},
                            const EquilibriumOptions& equilibrium = {});

  const HullIntegrator& integrator() const { return integrator_; }
  const Loading& loading() const { return loading_; }
  double length() const { return length_; }
  const EquilibriumOptions& equilibrium_options() const { return options_; }

  /// Upright floating equilibrium in calm water or on the wave surface.
  FloatingEquilibrium upright(const WaterSurface& surface = {}) const;
  /// GZ at the heel angles [rad] (any order, in [-pi, pi]).
  std::vector<RightingLeverPoint> righting_levers(const std::vector<double>& heels,
                                                  const WaterSurface& surface = {}) const;
  /// GM = dGZ/dphi at zero heel [m].
  double metacentric_height(const WaterSurface& surface = {}) const;
  /// xi_G of G when midship (x = 0) is at wave position xi_midship, for heading chi:
  /// xi_G = xi_midship + LCG cos(chi) (upright, level).
  double xi_g_for_midship_at(double xi_midship, double heading) const;

 private:
  HullIntegrator integrator_;
  Loading loading_;
  Attitude design_;
  double length_;
  EquilibriumOptions options_;
};

}  // namespace ship
