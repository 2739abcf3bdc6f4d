#pragma once
// A periodic orbit from a time series: the start of an orbit family where no Hopf point is at
// hand (an attractor seen in simulation, a forced response, a rotation).
//
//   1. Simulate from x0 over a transient (discarded; moderate tolerances).
//   2. Watch the trajectory cross a Poincare section:
//      - autonomous orbit: the hyperplane through x(t_s) normal to f(x(t_s)) (crossed in the
//        direction of f);
//      - rotation (a periodic coordinate advanced by more than two periods over the second half
//        of the transient): the levels x_i = x_i(t_s) + k P of that coordinate (P its period);
//      - periodically forced system: the stroboscopic section t = t_s + k * forcing period
//        (t_s a multiple of the forcing period).
//   3. The return map has converged when a crossing comes back to the crossing j before it,
//      |P_k - P_{k-j}|_inf <= return_tolerance (1 + |P_k|_inf) with periodic coordinates compared
//      modulo their period; the smallest such j is the number of crossings per period (for forced
//      systems the subharmonic order m, T = m * forcing period), and T = t_k - t_{k-j}.
//   4. One period from P_k is sampled on a collocation mesh from the integrator (the rotation's
//      shift read off as the nearest multiple of the period), converged by
//      correct_periodic_orbit and, optionally, once more on an error-equidistributing mesh.
//
// If no return is found (or the trajectory settles on an equilibrium) a NumericalError says what
// was tried: transient, section, number of crossings, the last return-map residuals.

#include <string>
#include <vector>

#include "cont/arclength/settings.hpp"
#include "cont/core/vector_field.hpp"
#include "cont/integrate/settings.hpp"
#include "cont/periodic/periodic_orbit.hpp"

namespace cont {

struct TimeSeriesStartSettings {
  double transient = 200.0;         // [model time] integrated and discarded first
  double observation_time = 500.0;  // [model time] longest time watched for a return after it
  int max_crossings = 300;          // section crossings examined at most
  int max_multiplicity = 8;         // crossings per period accepted (multi-loop orbits, m)
  double return_tolerance = 1e-6;   // relative, see step 3
  CollocationMesh mesh{40, 4};      // NTST, NCOL of the orbit returned
  bool adapt_mesh = true;           // re-converge once on an equidistributed mesh
  /// The transient only has to bring the trajectory near the attractor: moderate tolerances.
  IntegratorSettings transient_integrator = [] {
    IntegratorSettings s;
    s.rtol = 1e-7;
    s.atol = 1e-9;
    s.step_budget = 1000000;
    return s;
  }();
  /// The returns and the sampled period: tight, they are the collocation guess.
  IntegratorSettings integrator = [] {
    IntegratorSettings s;
    s.rtol = 1e-10;
    s.atol = 1e-12;
    return s;
  }();
  NewtonSettings newton;  // of the collocation corrector
};

/// What the time-series start saw.
struct TimeSeriesStartReport {
  std::string section;                   // "hyperplane", "periodic coordinate x", "stroboscopic"
  double transient = 0;                  // length actually integrated before the section (t_s)
  int crossings = 0;                     // section crossings recorded
  int multiplicity = 0;                  // crossings per period (forced: the subharmonic order m)
  double period_estimate = 0;            // t_k - t_{k-j} from the time series
  std::vector<double> return_residuals;  // per crossing, the smallest relative return distance
};

/// The periodic orbit (or rotation, or m-periodic forced response) that the trajectory from x0
/// settles on, converged by collocation, with its Floquet multipliers. For a forced system the
/// subharmonic order is period / forcing period (also in report->multiplicity); pass it as
/// `subharmonic` to the continuation. Throws NumericalError("periodic orbit from simulation",
/// what was tried) if none is found, InputError for bad arguments.
PeriodicOrbit periodic_orbit_from_simulation(const VectorField& field, const Vec& p, const Vec& x0,
                                             const TimeSeriesStartSettings& settings = {},
                                             TimeSeriesStartReport* report = nullptr);

}  // namespace cont
