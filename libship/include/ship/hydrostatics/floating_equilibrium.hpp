#pragma once
// Free sinkage and trim: the heave and trim at which a ship of given mass and centre of gravity
// floats at a given heel, in calm water or quasi-statically on a wave (Matsuda et al. 1997:
// heave and pitch trace their static equilibria; seed 002 digest M6).
//
// Equations: vertical force + weight = 0 and pitch moment about G = 0, in the horizontal frame
// (hydrostatics/attitude.hpp), for the restoring model chosen:
//   Buoyancy      the buoyancy of the volume below the surface through its centroid (the GZ of
//                 naval architecture; on a wave the SGISC "GZ on a wave", no Smith effect);
//   FroudeKrylov  the exact hydrostatic + incident-wave pressure (Smith effect,
//                 water_surface.hpp).
// Solved by damped Newton with a forward-difference Jacobian (the wrench is only C1 in heave and
// trim where a polygon vertex crosses the surface, which Newton tolerates); throws
// cont::NumericalError naming what it tried if it cannot converge (e.g. the ship cannot carry its
// mass at that heel).

#include "ship/hydrostatics/attitude.hpp"
#include "ship/hydrostatics/hull_integrator.hpp"

namespace ship {

enum class RestoringModel { Buoyancy, FroudeKrylov };

struct EquilibriumOptions {
  RestoringModel model = RestoringModel::Buoyancy;
  double tolerance = 1e-12;  // on |vertical force + W| / W and |pitch moment| / (W L)
  int max_iterations = 60;
};

struct FloatingEquilibrium {
  Attitude attitude;
  Wrench wrench;  // hydrostatic (+ wave) wrench at equilibrium, about G, horizontal frame
  int iterations = 0;
};

/// The restoring wrench of `model` (buoyancy or exact pressure).
Wrench restoring_wrench(const HullIntegrator& hull, const Loading& g, const Attitude& a,
                        const WaterSurface& surface, RestoringModel model);

/// Heave and trim at heel `heel`, starting from `guess` (its heel is ignored).
FloatingEquilibrium floating_equilibrium(const HullIntegrator& hull, const Loading& g, double heel,
                                         const WaterSurface& surface, const Attitude& guess,
                                         const EquilibriumOptions& options = {});

/// The attitude whose calm waterline passes through the draughts d_aft at x = -L/2 and d_fore at
/// x = +L/2 (heights above the keel), heel 0.
Attitude attitude_from_draughts(const Loading& g, double length, double draught_aft,
                                double draught_fore);

/// Draughts at the perpendiculars of an upright attitude: {aft, fore}.
std::pair<double, double> draughts_of(const Loading& g, const Attitude& a, double length);

}  // namespace ship
