#pragma once
// Periodic orbits: Newton on one orbit, families continued in one parameter by pseudo-arclength
// on the collocation problem, Floquet multipliers and stability at every orbit, detection and
// location of folds of cycles (LPC), period doublings (PD) and Neimark-Sacker points (NS),
// mesh adaptation by error equidistribution, starts from Hopf points.

#include <limits>
#include <memory>
#include <vector>

#include "cont/arclength/settings.hpp"
#include "cont/branch/branch.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/periodic/floquet.hpp"
#include "cont/periodic/periodic_orbit.hpp"

namespace cont {

struct OrbitSettings {
  ArclengthSettings arclength;  // bounds and direction refer to the free parameter
  int subharmonic = 1;          // forced systems: period in forcing periods
  bool compute_floquet = true;
  bool detect_folds = true;            // LPC: the parameter turns
  bool detect_period_doubling = true;  // a multiplier crosses -1
  bool detect_neimark_sacker = true;   // a complex pair crosses the unit circle
  int adapt_mesh_every = 5;            // re-equidistribute the mesh every k steps (0: never)
  double max_period = std::numeric_limits<double>::infinity();  // stop when T exceeds it
  /// Autonomous systems: period doublings and Neimark-Sacker points are detected only between
  /// orbits whose trivial multiplier is this close to 1. Beyond, the multipliers have lost
  /// their digits (e.g. an orbit near a homoclinic, where f(u(0)) and the unstable direction
  /// are nearly parallel) and a sign change of a test function means nothing; the branch says
  /// so in its warnings. Folds of cycles do not depend on the multipliers.
  double floquet_tolerance = 1e-4;
  std::shared_ptr<const FloquetSolver> floquet;                 // default: PeriodicSchurFloquet
};

/// A family of orbits: `points` summarise them (x = u(0), extra = {period, amplitude},
/// eigenvalues = Floquet multipliers, unstable = multipliers outside the unit circle);
/// orbits[i] is the full orbit of points[i].
struct OrbitBranch : Branch {
  std::vector<PeriodicOrbit> orbits;
};

/// Newton on the collocation problem from a guess (mesh, values, period, parameters, shift).
/// Throws NumericalError with the Newton history if it does not converge.
PeriodicOrbit correct_periodic_orbit(const VectorField& field, const PeriodicOrbit& guess,
                                     const NewtonSettings& newton = {}, int subharmonic = 1);

/// The Floquet multipliers of a converged orbit (default solver unless one is given).
FloquetMultipliers floquet_multipliers(const VectorField& field, const PeriodicOrbit& orbit,
                                       int subharmonic = 1, const FloquetSolver* solver = nullptr);

OrbitBranch continue_periodic_orbits(const VectorField& field, const PeriodicOrbit& start,
                                     int free_parameter, const OrbitSettings& settings = {});

/// The orbit family born at a Hopf point of an equilibrium branch, started along the critical
/// eigenvector (amplitude grows from 0). `mesh` gives NTST and NCOL.
OrbitBranch continue_orbits_from_hopf(const VectorField& field, const Branch& equilibria,
                                      const SpecialPoint& hopf, const CollocationMesh& mesh,
                                      const OrbitSettings& settings = {});

/// The period-doubled family born at a located period doubling of `family`: the orbit traversed
/// twice (period 2T, twice the mesh) is left along the flip eigenfunction v (v(1) = -v(0)),
/// continued as [v, -v]. For forced systems the subharmonic order doubles.
OrbitBranch switch_at_period_doubling(const VectorField& field, const OrbitBranch& family,
                                      const SpecialPoint& period_doubling,
                                      const OrbitSettings& settings = {});

/// The flip eigenfunction of a periodic orbit: the null vector of the collocation variational
/// operator with anti-periodic boundary conditions, values at the representation points
/// (n x points), unit L2 norm. Meaningful at (or near) a period doubling.
Mat flip_eigenfunction(const VectorField& field, const PeriodicOrbit& orbit, int subharmonic = 1);

/// A new mesh with the same NTST and NCOL equidistributing the estimated collocation error
/// (the NCOL-th derivative's variation, as AUTO's ADAPT): the orbit interpolated onto it.
PeriodicOrbit adapt_mesh(const PeriodicOrbit& orbit);

}  // namespace cont
