#include "analyses/surf_riding/exact_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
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
#include "ship/propulsion/calm_water_speed.hpp"

namespace analyses {

namespace {

constexpr const char* kExactThreshold = "exact surf-riding threshold";

// ship::Surge1Dof on one grid line (lambda fixed): the same equations with the Froude-Krylov
// amplitude precomputed, f = f1 H (f is linear in the wave height), instead of the hull
// integral at every evaluation. Same state, parameters and periodic coordinate.
class SurgeOnGridLine final : public cont::AutoDiffVectorField<SurgeOnGridLine> {
 public:
  SurgeOnGridLine(const ship::Surge1Dof& model, const cont::Vec& p)
      : model_(model), lambda_over_l_(p[ship::Surge1Dof::kLambdaOverL]) {
    const double lambda = lambda_over_l_ * model.length();
    celerity_ = model.celerity(p);
    force_per_height_ =
        model.surge_force_amplitude_at(p) / (p[ship::Surge1Dof::kSteepness] * lambda);
    sqrt_gl_ = std::sqrt(ship::kGravity * model.length());
    lambda_ = lambda;
  }
  std::string name() const override { return model_.name() + " (grid line)"; }
  int dim() const override { return 2; }
  const cont::Parameters& parameters() const override { return model_.parameters(); }
  std::vector<std::string> state_names() const override { return model_.state_names(); }
  std::vector<cont::PeriodicCoordinate> periodic_coordinates() const override {
    return model_.periodic_coordinates();
  }
  template <class S>
  void evaluate(double, const Eigen::Matrix<S, -1, 1>& x, const Eigen::Matrix<S, -1, 1>& p,
                Eigen::Matrix<S, -1, 1>& f) const {
    using std::sin;
    using M = ship::Surge1Dof;
    const S amplitude = force_per_height_ * p[M::kSteepness] * lambda_;
    const S n = ship::propeller_rate_for_speed(model_.thrust(), model_.resistance(),
                                               S(p[M::kFn] * sqrt_gl_));
    const S& u = x[M::kSpeed];
    f[M::kPosition] = (u - celerity_) / lambda_;
    f[M::kSpeed] = (model_.thrust()(u, n) - model_.resistance()(u) -
                    amplitude * sin(2.0 * ship::kPi * x[M::kPosition])) /
                   model_.virtual_mass();
  }

 private:
  const ship::Surge1Dof& model_;
  double lambda_over_l_, celerity_ = 0.0, force_per_height_ = 0.0, sqrt_gl_ = 0.0, lambda_ = 0.0;
};

}  // namespace

double surf_riding_existence_froude_number(const ship::Surge1Dof& model, const cont::Vec& p) {
  using M = ship::Surge1Dof;
  cont::Vec q = p;
  const double c = model.celerity(p);
  const double fn_c = c / std::sqrt(ship::kGravity * model.length());
  // The equilibria of Surge1Dof::surf_riding_equilibria, sin(k xi_G) = (T(c; n) - R(c)) / f,
  // with the wave force amplitude f (a hull integral, independent of Fn) computed once.
  const double f = model.surge_force_amplitude_at(p);
  auto exist = [&](double fn) {
    q[M::kFn] = fn;
    const double n = model.propeller_rate(q);
    return std::isfinite(n) && std::abs((model.thrust()(c, n) - model.resistance()(c)) / f) <= 1.0;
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
    throw cont::NumericalError(kExactThreshold, "the wave exerts no surge force on the hull");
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
    if (!e)
      throw cont::NumericalError(kExactThreshold, "no surf-riding equilibria at the trial Fn");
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
    throw cont::NumericalError(kExactThreshold, e.what());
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
  // Natural-parameter continuation along the line (cont::connection_line: Newton with Fn free
  // from the secant extrapolation of the two previous orbits, the factorisation kept).
  const SurgeOnGridLine line_model(model, out.front().orbit.parameters);
  cont::NewtonSettings newton;
  // Chord steps contract by about 0.25 here, so a case takes 10-15 of them (cheap) and a
  // refactorisation every few cases (contraction thresholds 0.1 to 0.5 all gave 122 to 142 ms
  // per line of 101 cases in bench_exact_threshold).
  newton.max_iterations = 30;
  const std::vector<std::optional<cont::ConnectingOrbit>> at = cont::connection_line(
      line_model, out.front().orbit, M::kSteepness, steepness, M::kFn, newton);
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
    if (at[j]) {  // converged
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
