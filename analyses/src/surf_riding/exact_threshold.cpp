#include "analyses/surf_riding/exact_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "analyses/surf_riding/existence.hpp"
#include "analyses/surf_riding/surge_balance.hpp"
#include "analyses/surf_riding/wave_checks.hpp"
#include "cont/connection/connection_solver.hpp"
#include "cont/core/errors.hpp"
#include "ship/definition/ship.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/models/surge_1dof.hpp"

namespace analyses {

namespace {

constexpr const char* kAlgorithm = "exact surf-riding threshold";

}  // namespace

double surf_riding_existence_froude_number(const ship::Surge1Dof& model, const cont::Vec& p) {
  using M = ship::Surge1Dof;
  cont::Vec q = p;
  const double fn_c = model.celerity(p) / std::sqrt(ship::kGravity * model.length());
  auto exist = [&](double fn) {
    q[M::kFn] = fn;
    return std::isfinite(model.propeller_rate(q)) && !model.surf_riding_equilibria(q).empty();
  };
  constexpr int kSteps = 200;
  double hi = fn_c;
  for (int i = kSteps - 1; i >= 1; --i) {
    const double fn = fn_c * i / kSteps;
    if (!exist(fn)) {
      double lo = fn;  // lo: none, hi: equilibria
      while (hi - lo > 1e-12 * fn_c) {
        const double mid = 0.5 * (lo + hi);
        (exist(mid) ? hi : lo) = mid;
      }
      return hi;
    }
    hi = fn;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

ExactThreshold exact_surf_riding_threshold(const ship::Ship& ship, const ship::RegularWave& wave,
                                           const ExactThresholdSettings& settings) {
  using M = ship::Surge1Dof;
  ExactThreshold out;
  out.lambda_over_l = wave.length / ship.length();
  out.steepness = wave.steepness();
  check_wave(out.lambda_over_l, out.steepness, "wave");
  const SurgeForceBalance balance = surge_force_balance(ship);
  out.celerity = wave.celerity();
  out.surge_force_amplitude = ship::surge_force_amplitude(ship, wave);
  const double c = out.celerity, f = out.surge_force_amplitude;
  out.fn_celerity = balance.froude_number(c);
  if (!(f > 0))
    throw cont::NumericalError(kAlgorithm, "the wave exerts no surge force on the hull");
  if (!(f > 0))
    throw cont::NumericalError(kAlgorithm, "the wave exerts no surge force on the hull");
  const M model(ship);
  cont::Vec p(3);
  p[M::kFn] = out.fn_celerity;
  p[M::kLambdaOverL] = out.lambda_over_l;
  p[M::kSteepness] = out.steepness;
  if (!std::isfinite(model.propeller_rate(p)))
    ship::propeller_rate_for_froude_number(ship, out.fn_celerity);  // throws the InputError
  // The fold where the equilibria are born; none if the wave holds the ship at every rate the
  // scan reaches: the search then starts at Fn_c / 200.
  out.fn_existence = surf_riding_existence_froude_number(model, p);
  const double fn_start =
      std::isfinite(out.fn_existence) ? out.fn_existence : out.fn_celerity / 200.0;

  // Distances in the state (xi_G/lambda, u) are scaled by (1, c): both O(1) on the wave.
  cont::Vec scale(2);
  scale << 1.0, c;
  cont::ConnectionSearch search;
  search.parameter = M::kFn;
  search.shift = cont::Vec(2);
  search.shift << -1.0, 0.0;  // the same saddle one wavelength back
  auto equilibria_at = [&model, &balance, c, f](const cont::Vec& q) {
    const auto e = surf_riding_equilibria(balance, c, f, model.propeller_rate(q));
    if (!e) throw cont::NumericalError(kAlgorithm, "no surf-riding equilibria at the trial Fn");
    return *e;
  };
  search.source_guess_at = [equilibria_at, c](const cont::Vec& q) {
    cont::Vec x(2);
    x << equilibria_at(q).second.xi_over_lambda, c;
    return x;
  };
  search.source_guess = search.source_guess_at(p);
  search.manifold.scale = scale;
  search.manifold.orientation = cont::Vec(2);
  search.manifold.orientation << -1.0, 0.0;  // the branch running back over the crest (u < c)
  search.manifold.max_time = 500.0 * wave.length / c;
  search.fates = [equilibria_at, scale](const cont::Saddle&, const cont::Saddle& target,
                                        const cont::Vec& q) {
    cont::ManifoldFates fates;
    fates.events.push_back(cont::reached_saddle("shifted crest saddle", target.x, 0.02, scale));
    fates.target_event = 0;
    cont::Vec trough(2);
    trough << equilibria_at(q).first.xi_over_lambda, target.x[1];
    fates.events.push_back(cont::converged_to_equilibrium("captured: surf-riding", trough, 0.02,
                                                          scale, {{M::kPosition, 1.0}}, -1));
    const double beyond = target.x[0] - 0.25;
    fates.events.push_back(cont::crossed_boundary(
        "overtaken: periodic surging", [beyond](const cont::Vec& x) { return beyond - x[0]; }, +1));
    // Captured early: turned back (u > c) before the shifted saddle. With positive surge
    // damping, d(T - R)/du < 0 (the condition of the Melnikov analysis too), the energy
    // (m + m_x)(u - c)^2 / 2 + potential of f sin(k xi) - (T(c) - R(c)) xi only falls, from the
    // source saddle's value, so a branch that turns can cross neither crest barrier again; this
    // spares following the weakly damped spiral into the trough equilibrium.
    // Counted only outside the target's neighbourhood (the min of the two conditions), so that
    // a branch turning inside it completes its passage, which the gap measures.
    const cont::Vec t_x = target.x;
    fates.events.push_back(cont::crossed_boundary(
        "captured: surf-riding (turned back)",
        [t_x, scale](const cont::Vec& x) {
          return std::min(x[1] - t_x[1], cont::scaled_distance(x, t_x, scale) - 0.02);
        },
        -1));
    // u < 0: thrown back, not captured, and outside the speed range of the resistance and
    // thrust fits (their polynomials may blow up there).
    fates.events.push_back(cont::crossed_boundary(
        "overtaken: thrown back (u < 0)", [](const cont::Vec& x) { return -x[1]; }, +1));
    return fates;
  };

  cont::BracketSettings bracket;
  bracket.tolerance = settings.bracket_tolerance;
  cont::ConnectionSettings bvp;
  bvp.endpoint_distance = settings.endpoint_distance;
  bvp.scale = scale;
  // The ends of the search: just inside (fold, celerity), where the saddle is hyperbolic.
  const double width = out.fn_celerity - fn_start;
  const double lo = fn_start + 1e-3 * width, hi = out.fn_celerity - 1e-3 * width;
  cont::ConnectionThreshold t;
  try {
    t = cont::connection_threshold(model, p, search, lo, hi, bracket, bvp);
  } catch (const cont::InputError& e) {
    // Both ends give the same fate: not a bad input of the user, a threshold outside (lo, hi).
    throw cont::NumericalError(kAlgorithm, e.what());
  }
  out.fn_cr = t.parameter;
  out.bracket_lo = t.bracket.bracket.lo;
  out.bracket_hi = t.bracket.bracket.hi;
  out.fate_lo = t.bracket.bracket.at_lo.outcome;
  out.fate_hi = t.bracket.bracket.at_hi.outcome;
  out.manifolds = t.bracket.bracket.evaluations;
  out.truncation_time = t.orbit.T;
  out.n_cr = model.propeller_rate(t.orbit.parameters);
  out.u_cr = out.fn_cr * std::sqrt(ship::kGravity * ship.length());
  out.orbit = t.orbit;
  return out;
}

std::vector<ExactThreshold> exact_surf_riding_line(const ship::Ship& ship, double lambda_over_l,
                                                   std::span<const double> steepness,
                                                   std::size_t* failures,
                                                   const ExactThresholdSettings& settings) {
  using M = ship::Surge1Dof;
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<ExactThreshold> out;
  if (failures) *failures = 0;
  if (steepness.empty()) return out;
  for (double s : steepness) check_wave(lambda_over_l, s, "wave");
  const auto wave_at = [&](double s) {
    return ship::RegularWave::from_ratios(ship.length(), lambda_over_l, s);
  };
  out.push_back(exact_surf_riding_threshold(ship, wave_at(steepness.front()), settings));
  if (steepness.size() == 1) return out;

  const M model(ship);
  const SurgeForceBalance balance = surge_force_balance(ship);
  const double sqrt_gl = std::sqrt(ship::kGravity * ship.length());
  cont::ConnectionCurveSettings curve;
  const bool rising = steepness.back() > steepness.front();
  curve.arclength.direction = rising ? +1 : -1;
  curve.arclength.initial_step = 0.05;
  curve.arclength.max_step = 0.5;
  curve.arclength.max_points = 20 * static_cast<int>(steepness.size()) + 50;
  curve.arclength.parameter_min = std::min(steepness.front(), steepness.back());
  curve.arclength.parameter_max = std::max(steepness.front(), steepness.back());
  curve.adapt_mesh_every = 10;
  for (std::size_t j = 1; j < steepness.size(); ++j) {
    const double s = steepness[j];
    curve.events.push_back(
        {std::to_string(j),
         [s](const cont::ConnectingOrbit& o) { return o.parameters[M::kSteepness] - s; }, false});
  }
  const cont::ConnectionCurve c =
      cont::continue_connection(model, out.front().orbit, M::kSteepness, M::kFn, curve);
  std::vector<const cont::ConnectingOrbit*> at(steepness.size(), nullptr);
  for (std::size_t e = 0; e < c.events.size(); ++e)
    at[static_cast<std::size_t>(std::stoul(c.event_names[e]))] = &c.orbits[c.events[e]];
  // The last grid value is the continuation's bound: its end point.
  if (!c.failed && !c.orbits.empty() &&
      std::abs(c.orbits.back().parameters[M::kSteepness] - steepness.back()) <= 1e-12)
    at.back() = &c.orbits.back();
  for (std::size_t j = 1; j < steepness.size(); ++j) {
    ExactThreshold t;
    const auto wave = wave_at(steepness[j]);
    t.lambda_over_l = lambda_over_l;
    t.steepness = steepness[j];
    t.celerity = wave.celerity();
    t.surge_force_amplitude = ship::surge_force_amplitude(ship, wave);
    t.fn_celerity = balance.froude_number(t.celerity);
    cont::Vec q(3);
    q[M::kFn] = t.fn_celerity;
    q[M::kLambdaOverL] = lambda_over_l;
    q[M::kSteepness] = steepness[j];
    t.fn_existence = surf_riding_existence_froude_number(model, q);
    t.bracket_lo = t.bracket_hi = nan;
    if (at[j]) {
      t.fn_cr = at[j]->parameters[M::kFn];
      t.n_cr = model.propeller_rate(at[j]->parameters);
      t.u_cr = t.fn_cr * sqrt_gl;
      t.truncation_time = at[j]->T;
    } else {
      t.fn_cr = t.n_cr = t.u_cr = nan;
      if (failures) ++*failures;
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace analyses
