#pragma once
// Righting levers GZ(phi) with free sinkage and trim at constant displacement, in calm water and
// quasi-statically on a regular wave with G at any position xi_G on it (GZ(phi; xi_G/lambda)),
// for heel angles through 180 deg; the metacentric height as the slope of GZ at zero heel.
//
// GZ = -K / W with K the roll moment about the horizontal x_h axis through G of the restoring
// wrench at the floating equilibrium (hydrostatics/floating_equilibrium.hpp), W = m g: positive
// GZ rights the ship (for phi > 0 the centre of buoyancy lies to starboard of G). In calm water
// with the pitch moment balanced, the buoyancy passes through the vertical plane x_h = 0 and
// GZ is the transverse horizontal distance from G to it.
//
// Heel angles are solved outwards from the upright equilibrium (each from its neighbour, steps
// halved when Newton fails), so any sequence of angles in [-pi, pi] may be asked for.

#include <vector>

#include "ship/hydrostatics/floating_equilibrium.hpp"

namespace ship {

struct RightingLeverPoint {
  double heel = 0.0;  // phi [rad]
  double gz = 0.0;    // [m]
  Attitude attitude;  // equilibrium heave and trim at this heel
};

/// GZ at each heel (any order, in [-pi, pi]); `upright_guess` starts the upright equilibrium.
std::vector<RightingLeverPoint> righting_lever_curve(const HullIntegrator& hull, const Loading& g,
                                                     const WaterSurface& surface,
                                                     const std::vector<double>& heels,
                                                     const Attitude& upright_guess,
                                                     const EquilibriumOptions& options = {});

/// dGZ/dphi at phi = 0 [m] from central differences of the equilibrium GZ at steps 8e-3, 4e-3,
/// 2e-3 rad, Richardson-extrapolated in powers of the step (first power included: a polygon vertex
/// at the waterline makes GZ only C1 there): in calm water and on a wave (GM on the wave).
double metacentric_height(const HullIntegrator& hull, const Loading& g, const WaterSurface& surface,
                          const Attitude& upright_guess, const EquilibriumOptions& options = {});

/// Calm-water upright hydrostatics of the waterline through the draughts at the perpendiculars
/// (heights above the keel): volume, centres, waterplane, metacentric radii.
struct UprightHydrostatics {
  double draught_aft = 0.0, draught_fore = 0.0;  // [m]
  double volume = 0.0;                           // [m^3]
  double displacement = 0.0;                     // rho V [kg]
  double lcb = 0.0;                              // x of B [m from midship]
  double kb = 0.0;                               // height of B above the keel [m]
  double waterplane_area = 0.0;                  // A_W [m^2]
  double lcf = 0.0;                              // x of the waterplane centroid F [m from midship]
  double bm_transverse = 0.0;                    // I_T / V [m]
  double bm_longitudinal = 0.0;                  // I_L (about F) / V [m]
  double km_transverse = 0.0;                    // KB + BM_T [m]
  double tonnes_per_cm = 0.0;                    // rho A_W / 1e5 [t/cm]
  double moment_to_trim_cm = 0.0;                // Delta BM_L / (100 L) [t m/cm]
};

UprightHydrostatics upright_hydrostatics(const HullIntegrator& hull, double length,
                                         double draught_aft, double draught_fore);

}  // namespace ship
