#pragma once
// Periodic orbits by multiple shooting (shooting_problem.hpp): Newton on one orbit, families
// continued in one parameter by pseudo-arclength exactly as for collocation, with the Floquet
// multipliers of every orbit from the segment monodromies and detection and location of folds of
// cycles (LPC), period doublings (PD) and Neimark-Sacker points (NS). Orbits are returned as
// PeriodicOrbit on the guess's collocation mesh (sampled from the integrator's dense output), so
// the two methods give the same result types and can be compared point by point.

#include "cont/arclength/settings.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/periodic/shooting_floquet.hpp"
#include "cont/periodic/shooting_problem.hpp"

namespace cont {

/// Newton on the shooting problem from a guess (values sampled at the segment nodes, period,
/// parameters, shift). The result is sampled onto guess.mesh and carries the shooting
/// multipliers. Throws NumericalError with the Newton history if it does not converge.
PeriodicOrbit correct_shooting_orbit(const VectorField& field, const PeriodicOrbit& guess,
                                     const ShootingSettings& shooting = {},
                                     const NewtonSettings& newton = {}, int subharmonic = 1);

/// The shooting multipliers of an orbit that is already converged (by either method): the
/// segment monodromies along the orbit's own states at the nodes.
FloquetMultipliers shooting_floquet_multipliers(const VectorField& field,
                                                const PeriodicOrbit& orbit,
                                                const ShootingSettings& shooting = {},
                                                int subharmonic = 1);

/// A family of orbits by shooting from `start` (corrected first), continued in `free_parameter`.
/// Uses settings.arclength, subharmonic, compute_floquet, detect_*, max_period; the collocation
/// options (floquet solver, adapt_mesh_every) do not apply. The branch has the layout of
/// continue_periodic_orbits (extra = {period, amplitude}, orbits on start.mesh).
OrbitBranch continue_shooting_orbits(const VectorField& field, const PeriodicOrbit& start,
                                     int free_parameter, const OrbitSettings& settings = {},
                                     const ShootingSettings& shooting = {});

}  // namespace cont
