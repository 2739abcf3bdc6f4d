#include "analyses/surf_riding/simulated_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "analyses/surf_riding/exact_threshold.hpp"
#include "analyses/surf_riding/existence.hpp"
#include "analyses/surf_riding/surge_balance.hpp"
#include "analyses/surf_riding/wave_checks.hpp"
#include "cont/connection/threshold_bracket.hpp"  // GapSample
#include "cont/core/errors.hpp"
#include "cont/integrate/integrator.hpp"
#include "ship/definition/ship.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/models/surge_1dof.hpp"

namespace analyses {

namespace {
constexpr const char* kSimulatedThreshold = "simulated surf-riding threshold";
}

SimulatedThreshold simulated_surf_riding_threshold(const ship::Ship& ship,
                                                   const ship::RegularWave& wave,
                                                   const SimulatedThresholdSettings& settings) {
  using M = ship::Surge1Dof;
  SimulatedThreshold out;
  out.lambda_over_l = wave.length / ship.length();
  out.steepness = wave.steepness();
  check_wave(out.lambda_over_l, out.steepness, "wave");
  if (!(settings.tolerance > 0))
    throw cont::InputError(kSimulatedThreshold, "tolerance", "must be > 0");
  const SurgeForceBalance balance = surge_force_balance(ship);
  out.celerity = wave.celerity();
  out.surge_force_amplitude = ship::surge_force_amplitude(ship, wave);
  const double c = out.celerity, f = out.surge_force_amplitude;
  out.fn_celerity = balance.froude_number(c);
  if (!(f > 0))
    throw cont::NumericalError(kSimulatedThreshold, "the wave exerts no surge force on the hull");
  const M model(ship);
  cont::Vec p(3);
  p[M::kFn] = out.fn_celerity;
  p[M::kLambdaOverL] = out.lambda_over_l;
  p[M::kSteepness] = out.steepness;
  const double sqrt_gl = std::sqrt(ship::kGravity * ship.length());
  out.fn_existence = surf_riding_existence_froude_number(model, p);
  const double fn_start =
      std::isfinite(out.fn_existence) ? out.fn_existence : out.fn_celerity / 200.0;
  cont::IntegratorSettings integrator;
  integrator.method = cont::IntegrationMethod::Adams;
  integrator.rtol = 1e-10;
  integrator.atol = 1e-12;
  integrator.step_budget = 10000000;

  auto run = [&](double fn) {
    p[M::kFn] = fn;
    const auto e = surf_riding_equilibria(balance, c, f, model.propeller_rate(p));
    if (!e)
      throw cont::NumericalError(kSimulatedThreshold, "no surf-riding equilibria at the trial Fn");
    const double xi_s = e->second.xi_over_lambda, xi_t = e->first.xi_over_lambda;
    cont::Vec x0(2);
    x0 << xi_s, fn * sqrt_gl;
    cont::IntegrationRequest request;
    // Captured: within 1e-3 (scaled by (1, c)) of a lift of the trough equilibrium.
    request.events.push_back({"captured",
                              [xi_t, c](double, const cont::Vec& x) {
                                const double d = x[0] - xi_t - std::round(x[0] - xi_t);
                                return std::hypot(d, (x[1] - c) / c) - 1e-3;
                              },
                              cont::EventDirection::Falling, true});
    // Overtaken: passed by `overtaken_waves` waves without being captured (a ship may be
    // overtaken by a few waves before it is captured: the transient).
    const double passed = settings.overtaken_waves;
    request.events.push_back(
        {"overtaken", [xi_s, passed](double, const cont::Vec& x) { return (xi_s - passed) - x[0]; },
         cont::EventDirection::Rising, true});
    // Thrown back (u < 0): not captured, and outside the speed range of the resistance and
    // thrust fits (their polynomials may blow up there): counted as overtaken.
    request.events.push_back({"thrown back", [](double, const cont::Vec& x) { return -x[1]; },
                              cont::EventDirection::Rising, true});
    const auto traj = cont::integrate(model, p, 0.0, x0, settings.max_encounters * wave.length / c,
                                      integrator, request);
    out.steps += traj.statistics.steps;
    ++out.simulations;
    if (!traj.stopped_by_event()) {
      std::ostringstream os;
      os.precision(12);
      os << "the run at Fn = " << fn << " is neither captured nor overtaken after "
         << settings.max_encounters << " wave periods";
      throw cont::NumericalError(kSimulatedThreshold, os.str());
    }
    const bool captured = traj.events[*traj.terminal_event].index == 0;
    return cont::GapSample{fn, captured ? -1.0 : 1.0, captured ? -1 : +1,
                           captured ? "captured: surf-riding" : "overtaken: periodic surging"};
  };
  // Plain bisection on the outcome: all a simulation tells.
  const double width = out.fn_celerity - fn_start;
  double lo = fn_start + 1e-3 * width, hi = out.fn_celerity - 1e-3 * width;
  cont::GapSample at_lo = run(lo), at_hi = run(hi);
  if (at_lo.side == at_hi.side)
    throw cont::NumericalError(kSimulatedThreshold,
                               "both ends of the search give the same outcome (" + at_lo.outcome +
                                   "): the threshold is not between "
                                   "the existence fold and the celerity");
  while (hi - lo > settings.tolerance) {
    const double mid = 0.5 * (lo + hi);
    const cont::GapSample s = run(mid);
    if (s.side == at_lo.side) {
      lo = mid;
      at_lo = s;
    } else {
      hi = mid;
      at_hi = s;
    }
  }
  out.bracket_lo = lo;
  out.bracket_hi = hi;
  out.outcome_lo = at_lo.outcome;
  out.outcome_hi = at_hi.outcome;
  out.fn_cr = 0.5 * (lo + hi);
  p[M::kFn] = out.fn_cr;
  out.n_cr = model.propeller_rate(p);
  out.u_cr = out.fn_cr * sqrt_gl;
  return out;
}

}  // namespace analyses
