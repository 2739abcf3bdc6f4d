#include "analyses/broaching/overtaken_motion.hpp"

#include <cmath>

#include "analyses/broaching/averaged_overtaken_motion.hpp"
#include "cont/core/errors.hpp"
#include "cont/periodic/from_time_series.hpp"
#include "ship/models/four_dof.hpp"
#include "ship/models/six_dof.hpp"

namespace analyses {

cont::PeriodicOrbit overtaken_orbit(const ship::FourDof& model, double fn, double course,
                                    double steepness, const cont::CollocationMesh& mesh,
                                    std::string* method) {
  using ship::FourDof;
  if (model.frozen_rudder())
    throw cont::InputError("overtaken motion", "model", "needs the autopilot variant");
  if (!(fn > 0.0)) throw cont::InputError("overtaken motion", "fn", "must be > 0");
  cont::Vec p = model.parameters().defaults();
  p[FourDof::kFn] = fn;
  p[FourDof::kCourse] = course;
  p[FourDof::kSteepness] = steepness;
  const double u0 = fn * std::sqrt(ship::kGravity * model.length());
  const double c = model.celerity();
  if (!(u0 * std::cos(course) < c))
    throw cont::InputError("overtaken motion", "fn", "the calm-water speed reaches the celerity");
  // The averaged approximation (one harmonic of the encounter), corrected by collocation on the
  // mesh and once more on its equidistributed remesh; the time-domain run where that fails. (A
  // run's return map contracts only as fast as the weakly damped roll decays, and off chi_c = 0
  // it may first accept the return after two waves: the one-wave orbit traversed twice.)
  try {
    const cont::AveragedRotation avg = averaged_overtaken_motion(model, fn, course, steepness);
    cont::PeriodicOrbit guess;
    guess.mesh = mesh;
    guess.values.resize(model.dim(), guess.mesh.points());
    for (int k = 0; k < guess.mesh.points(); ++k)
      guess.values.col(k) = avg.state_at(2.0 * ship::kPi * guess.mesh.time(k));
    guess.period = avg.period();
    guess.parameters = p;
    guess.shift = cont::Vec::Zero(model.dim());
    guess.shift[FourDof::kPosition] = -1.0;
    cont::PeriodicOrbit corrected = cont::correct_periodic_orbit(model, guess);
    corrected = cont::correct_periodic_orbit(model, cont::adapt_mesh(corrected));
    corrected.floquet = cont::floquet_multipliers(model, corrected);
    if (method) *method = "averaged approximation, corrected by collocation";
    return corrected;
  } catch (const cont::NumericalError&) {
  }
  // The roll mode may be damped weakly (a few tenths of a percent of critical): the return map
  // then contracts slowly, and the collocation corrector starts from a return within 1e-4.
  const double encounter = model.wavelength() / (c - u0 * std::cos(course));
  cont::Vec x0 = cont::Vec::Zero(model.dim());
  x0[FourDof::kPosition] = 0.5;
  x0[FourDof::kSurge] = u0;
  x0[FourDof::kHeading] = course;
  cont::TimeSeriesStartSettings start;
  start.transient = 100.0 * encounter;
  start.observation_time = 100.0 * encounter;
  start.return_tolerance = 1e-4;
  start.mesh = mesh;
  if (method) *method = "time-domain run, corrected by collocation";
  return cont::periodic_orbit_from_simulation(model, p, x0, start);
}

cont::PeriodicOrbit overtaken_orbit(const ship::SixDof& model, double fn, double course,
                                    double steepness, const cont::CollocationMesh& mesh,
                                    std::string* method) {
  using ship::SixDof;
  std::string reduced_method;
  const cont::PeriodicOrbit reduced =
      overtaken_orbit(model.manoeuvring(), fn, course, steepness, mesh, &reduced_method);
  cont::PeriodicOrbit guess = reduced;
  guess.values.resize(model.dim(), reduced.mesh.points());
  for (int k = 0; k < reduced.mesh.points(); ++k)
    guess.values.col(k) = model.state_from(reduced.values.col(k));
  guess.shift = cont::Vec::Zero(model.dim());
  guess.shift[SixDof::kPosition] = -1.0;
  guess.floquet = {};
  try {
    cont::PeriodicOrbit corrected = cont::correct_periodic_orbit(model, guess);
    corrected = cont::correct_periodic_orbit(model, cont::adapt_mesh(corrected));
    corrected.floquet = cont::floquet_multipliers(model, corrected);
    if (method)
      *method = "the 4-DOF orbit (" + reduced_method + "), lifted and corrected by collocation";
    return corrected;
  } catch (const cont::NumericalError&) {
  }
  const double u0 = fn * std::sqrt(ship::kGravity * model.manoeuvring().length());
  const double encounter =
      model.manoeuvring().wavelength() / (model.manoeuvring().celerity() - u0 * std::cos(course));
  cont::TimeSeriesStartSettings start;
  start.transient = 100.0 * encounter;
  start.observation_time = 100.0 * encounter;
  start.return_tolerance = 1e-4;
  start.mesh = mesh;
  if (method) *method = "time-domain run from the lifted 4-DOF orbit, corrected by collocation";
  return cont::periodic_orbit_from_simulation(model, guess.parameters, guess.values.col(0), start);
}

OvertakenMotion overtaken_motion(const ship::FourDof& model, double fn, double course,
                                 double steepness, double fn_max,
                                 const OvertakenMotionSettings& settings) {
  using ship::FourDof;
  if (!(fn > 0.0 && fn < fn_max))
    throw cont::InputError("overtaken motion", "fn", "must satisfy 0 < fn < fn_max");
  OvertakenMotion out;
  out.start = overtaken_orbit(model, fn, course, steepness, settings.mesh, &out.start_method);
  const double u0 = fn * std::sqrt(ship::kGravity * model.length());
  const double encounter = model.wavelength() / (model.celerity() - u0 * std::cos(course));
  cont::OrbitSettings os;
  os.arclength.parameter_max = fn_max;
  os.arclength.direction = +1;
  os.arclength.max_points = settings.max_orbits;
  os.arclength.initial_step = 1e-3;
  os.arclength.max_step = 0.05;
  os.max_period = settings.max_period_waves * encounter;
  out.family = cont::continue_periodic_orbits(model, out.start, FourDof::kFn, os);
  return out;
}

}  // namespace analyses
