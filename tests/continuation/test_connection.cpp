// Heteroclinic connections and thresholds: the damped pendulum with constant torque
// x'' + a x' + sin x = g, whose saddle at x_s = pi - asin g connects to its copy x_s + 2 pi at
// the rotation threshold g = g_c(a). Checked: the bracket from the manifold's fates against the
// boundary-value problem, both against Melnikov's small-damping asymptotics g_c ~ 4 a / pi (the
// energy balance 2 pi g = a int v dx on the undamped separatrix v = 2 cos(x/2)), convergence in
// the truncation interval T, and the threshold curve up to the saddle-node line g = 1.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/connection/connection_problem.hpp"
#include "cont/connection/connection_solver.hpp"
#include "cont/core/errors.hpp"
#include "cont/equilibrium/equilibrium_continuation.hpp"
#include "cont/integrate/integrator.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "cont/testbed/models.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

Vec pendulum_parameters(double a, double g) {
  Vec p(2);
  p << a, g;
  return p;
}

// The search for g_c at damping a: the branch of W^u(x_s) with v > 0; captured (side -1) when
// it converges to a lift of the stable equilibrium asin g, overtaken (side +1) when it passes
// the shifted saddle and goes on to x_s + 2 pi + 1.
cont::ConnectionSearch pendulum_search() {
  cont::ConnectionSearch search;
  search.parameter = 1;  // g
  search.source_guess = Vec(2);
  search.source_guess << kPi - 0.1, 0.0;
  search.shift = Vec(2);
  search.shift << 2 * kPi, 0.0;
  search.manifold.orientation = Vec(2);
  search.manifold.orientation << 1.0, 0.0;
  search.manifold.max_time = 2000.0;
  search.fates = [](const cont::Saddle& source, const cont::Saddle& target, const Vec& p) {
    cont::ManifoldFates f;
    const Vec scale = Vec::Ones(2);
    f.events.push_back(cont::reached_saddle("shifted saddle", target.x, 0.05, scale));
    f.target_event = 0;
    Vec stable(2);
    stable << std::asin(p[1]), 0.0;
    f.events.push_back(cont::converged_to_equilibrium("captured by the stable equilibrium", stable,
                                                      0.05, scale, {{0, 2 * kPi}}, -1));
    const double beyond = target.x[0] + 1.0;
    f.events.push_back(cont::crossed_boundary(
        "overtaken: passed the shifted saddle", [beyond](const Vec& x) { return x[0] - beyond; },
        +1));
    (void)source;
    return f;
  };
  return search;
}

struct Threshold {
  cont::ConnectionThreshold result;
  double melnikov = 0.0;
};

Threshold pendulum_threshold(const cont::testbed::Pendulum& pendulum, double a) {
  const double melnikov = 4 * a / kPi;
  cont::BracketSettings bracket;
  bracket.tolerance = 1e-11;
  cont::ConnectionSettings settings;
  settings.endpoint_distance = 1e-5;
  // Melnikov's value is within 30 % below a < 1 (the ratio falls to 0.86 at a = 1).
  const double lo = 0.6 * melnikov, hi = std::min(1.2 * melnikov, 0.999);
  return {cont::connection_threshold(pendulum, pendulum_parameters(a, 0.0), pendulum_search(), lo,
                                     hi, bracket, settings),
          melnikov};
}

TEST(PendulumConnection, BracketAndBoundaryValueProblemAgree) {
  const cont::testbed::Pendulum pendulum;
  for (double a : {0.05, 0.3, 1.0}) {
    const Threshold t = pendulum_threshold(pendulum, a);
    const auto& br = t.result.bracket.bracket;
    std::printf("a = %.2f: bracket [%.13f, %.13f] (%d manifolds), BVP g_c = %.13f (T = %.1f)\n", a,
                br.lo, br.hi, br.evaluations, t.result.parameter, t.result.orbit.T);
    EXPECT_EQ(br.at_lo.side, -1);  // below the threshold the ship ... the pendulum is captured
    EXPECT_EQ(br.at_hi.side, +1);
    EXPECT_LE(br.width(), 1e-11);
    EXPECT_NEAR(t.result.parameter, 0.5 * (br.lo + br.hi), 1e-8);
    // The BVP solution is a connection: it starts and ends next to the two saddles, which are
    // 2 pi apart.
    const auto ends = cont::connection_ends(pendulum, t.result.orbit);
    EXPECT_LT(ends.start_distance, 1e-3);
    EXPECT_LT(ends.end_distance, 1e-3);
    EXPECT_NEAR(t.result.orbit.target[0] - t.result.orbit.source[0], 2 * kPi, 1e-14);
    EXPECT_NEAR(std::sin(t.result.orbit.source[0]), t.result.parameter, 1e-12);
  }
}

TEST(PendulumConnection, MelnikovAsymptoticsForSmallDamping) {
  // g_c / (4 a / pi) -> 1 as a -> 0, and falls below 1 ever more as a grows (the separatrix
  // deforms; the next Melnikov order is O(a^3)).
  const cont::testbed::Pendulum pendulum;
  double previous = 1.0;
  for (double a : {0.05, 0.1, 0.2, 0.4, 0.8}) {
    const Threshold t = pendulum_threshold(pendulum, a);
    const double ratio = t.result.parameter / t.melnikov;
    std::printf("a = %.2f: g_c = %.12f, 4a/pi = %.12f, ratio %.6f\n", a, t.result.parameter,
                t.melnikov, ratio);
    if (a == 0.05) {
      EXPECT_NEAR(ratio, 1.0, 5e-3);
    }
    EXPECT_LT(ratio, previous);
    previous = ratio;
  }
}

TEST(PendulumConnection, ThresholdConvergesAsTheTruncationIntervalGrows) {
  // With projection boundary conditions the parameter error of the truncated problem decays
  // exponentially in T (Beyn 1990). Its rate, for a planar saddle with eigenvalues lambda_u > 0 >
  // -mu_s and the ends balanced (lengthen_connection: d0 exp(-lambda_u T0) = d1 exp(-mu_s T1) =
  // D, T0 + T1 = T): x(0) on E^u instead of W^u is off by O(d0^2), x(T) on E^s instead of W^s
  // by O(d1^2), and each deviation moves the parameter by its product with the adjoint solution
  // psi(t) = exp(-int div f) f^perp, |psi| ~ exp(mu_s t) at t -> -inf and exp(-lambda_u t) at
  // t -> +inf (div f = lambda_u - mu_s at the saddle). So the start contributes
  // exp(-(2 lambda_u + mu_s) T0), the end exp(-(2 mu_s + lambda_u) T1), and with
  // T0 = mu_s T / (lambda_u + mu_s), T1 = lambda_u T / (lambda_u + mu_s) the error decays like
  // exp(-r T), r = min((2 lambda_u + mu_s) mu_s, (2 mu_s + lambda_u) lambda_u) / (lambda_u + mu_s).
  const cont::testbed::Pendulum pendulum;
  const double a = 0.3;
  const Threshold t = pendulum_threshold(pendulum, a);
  const cont::Saddle s =
      cont::analyse_saddle(pendulum, t.result.orbit.source, t.result.orbit.parameters);
  const double lu = s.leading_unstable_rate, ls = -s.leading_stable_rate;
  const double r = std::min((2 * lu + ls) * ls, (2 * ls + lu) * lu) / (lu + ls);
  cont::ConnectionSettings settings;
  settings.T = 8.0;
  const auto& br = t.result.bracket;
  const auto& closer =
      std::abs(br.bracket.at_lo.gap) <= std::abs(br.bracket.at_hi.gap) ? br.lo : br.hi;
  cont::ConnectingOrbit guess = cont::connection_guess(pendulum, closer, settings);
  guess.shift = pendulum_search().shift;
  cont::ConnectingOrbit orbit = cont::solve_connection(pendulum, guess, 1, settings);
  const double dT = 2.0;
  std::vector<double> g{orbit.parameters[1]};
  for (int k = 0; k < 6; ++k) {
    orbit = cont::lengthen_connection(pendulum, orbit, orbit.T + dT, 1, settings);
    g.push_back(orbit.parameters[1]);
  }
  std::printf("r = %.4f; T, g_c(T) - g_c(BVP at T = %.1f):\n", r, t.result.orbit.T);
  for (std::size_t k = 0; k < g.size(); ++k)
    std::printf("  T = %4.1f  %+.3e\n", 8.0 + dT * static_cast<double>(k),
                g[k] - t.result.parameter);
  for (std::size_t k = 1; k + 1 < g.size(); ++k) {
    const double observed = std::log(std::abs((g[k] - g[k - 1]) / (g[k + 1] - g[k]))) / dT;
    std::printf("  observed rate %.4f\n", observed);
    EXPECT_NEAR(observed, r, 0.05 * r) << "increment " << k;
  }
  EXPECT_NEAR(g.back(), t.result.parameter, 1e-9);
}

}  // namespace

namespace {

// At g = 1 the saddle and the stable equilibrium merge in a saddle-node at x = pi/2 (f_x has
// eigenvalues 0, along (1, 0), and -a, along (1, -a)). The threshold curve ends there at the
// damping a* where the centre-unstable manifold of the saddle-node returns to its copy
// 2 pi on along the copy's strong stable manifold (a non-central saddle-node homoclinic orbit).
// An independent shooting for a*: the signed gap, on the line x = pi/2 + 2 pi - eta, between the
// centre-unstable manifold and the strong stable manifold of the copy (grown backward in time
// from the copy along -(1, -a), seed error O(1e-8)). The centre manifold v = h(u), u = x - pi/2,
// solves h' h = 1 - cos u - a h: h = u^2 / (2a) - u^3 / (2 a^3) + (5 / (4 a^4) - 1/24) u^4 / a
// + O(u^5); its seed is taken at u = 0.05 (error ~ 3e-7), because the centre dynamics
// u' ~ u^2 / (2a) leave the saddle-node only in a time ~ 2a / u.
cont::GapSample saddle_node_gap(const cont::testbed::Pendulum& pendulum, double a) {
  const Vec p = pendulum_parameters(a, 1.0);
  const double u = 0.05, delta = 1e-4, eta = 0.5;
  const double line = kPi / 2 + 2 * kPi - eta;
  cont::IntegratorSettings tight = cont::ManifoldSettings::default_integrator();
  cont::IntegrationRequest request;
  request.events = {{"line", [line](double, const Vec& x) { return x[0] - line; },
                     cont::EventDirection::Both, true}};
  Vec cu(2), ss(2);
  cu << kPi / 2 + u, u * u / (2 * a) - std::pow(u, 3) / (2 * std::pow(a, 3)) +
                         (5 / (4 * std::pow(a, 4)) - 1.0 / 24) * std::pow(u, 4) / a;
  ss << kPi / 2 + 2 * kPi - delta, a * delta;
  const auto forward = cont::integrate(pendulum, p, 0.0, cu, 200.0, tight, request);
  const auto backward = cont::integrate(pendulum, p, 0.0, ss, -200.0, tight, request);
  EXPECT_TRUE(forward.stopped_by_event() && backward.stopped_by_event());
  const double gap = forward.final_point.x[1] - backward.final_point.x[1];
  return {a, gap, gap > 0 ? +1 : -1, gap > 0 ? "rotation at g = 1" : "saddle-node on the circle"};
}

TEST(PendulumConnection, ThresholdCurveMeetsTheSaddleNodeLineAtFiniteDamping) {
  const cont::testbed::Pendulum pendulum;
  // Start: the threshold at a = 0.5 on a long interval (the saddle's unstable rate falls to 0
  // as the curve approaches g = 1).
  const Threshold t = pendulum_threshold(pendulum, 0.5);
  cont::ConnectingOrbit start = cont::lengthen_connection(pendulum, t.result.orbit, 150.0, 1);
  cont::ConnectionCurveSettings settings;
  settings.arclength.initial_step = 0.05;
  settings.arclength.max_step = 0.1;
  settings.arclength.max_points = 200;
  settings.arclength.parameter_max = 3.0;
  const std::vector<double> eps{0.04, 0.01, 0.0025};
  for (double e : eps)
    settings.events.push_back(
        {"g = 1 - " + std::to_string(e),
         [e](const cont::ConnectingOrbit& o) { return o.parameters[1] - (1 - e); },
         e == eps.back()});
  const cont::ConnectionCurve curve = cont::continue_connection(pendulum, start, 0, 1, settings);
  ASSERT_EQ(curve.events.size(), eps.size()) << curve.stop_reason;
  // g_c increases with a along the curve, and stays below 1.
  for (std::size_t i = 1; i < curve.orbits.size(); ++i) {
    EXPECT_GT(curve.orbits[i].parameters[0], curve.orbits[i - 1].parameters[0] - 1e-12);
    EXPECT_GT(curve.orbits[i].parameters[1], curve.orbits[i - 1].parameters[1] - 1e-12);
  }
  std::vector<double> a_at;
  for (std::size_t k = 0; k < eps.size(); ++k) {
    const auto& o = curve.orbits[curve.events[k]];
    EXPECT_NEAR(o.parameters[1], 1 - eps[k], 1e-10);
    a_at.push_back(o.parameters[0]);
    std::printf("curve: g = %.3f at a = %.10f\n", o.parameters[1], o.parameters[0]);
  }
  // Near g = 1 the saddle sits sqrt(2 eps) from the saddle-node (sin x_s = 1 - eps), and the
  // target's stable manifold, the strong stable leaf through the shifted saddle, moves with it:
  // a is smooth in s = sqrt(eps), here s = 0.2, 0.1, 0.05. Richardson extrapolation to s = 0
  // (two eliminations: error O(s^3)).
  const double r1 = 2 * a_at[1] - a_at[0], r2 = 2 * a_at[2] - a_at[1];
  const double a_star_curve = (4 * r2 - r1) / 3;
  std::printf("s-halving increments %.6f %.6f\n", a_at[1] - a_at[0], a_at[2] - a_at[1]);
  // The shooting value.
  cont::BracketSettings bs;
  bs.tolerance = 1e-9;
  const auto b =
      cont::bracket_threshold([&](double a) { return saddle_node_gap(pendulum, a); }, 0.8, 1.6, bs);
  const double a_star_shooting = 0.5 * (b.lo + b.hi);
  std::printf("a* = %.8f (curve, extrapolated), %.8f (shooting at g = 1, %d integrations)\n",
              a_star_curve, a_star_shooting, b.evaluations);
  EXPECT_NEAR(a_star_curve, a_star_shooting, 1e-4);
}

}  // namespace

namespace {

TEST(LorenzConnection, HomoclinicOrbitIsTheLargePeriodLimitOfTheHopfFamily) {
  // sigma = 10, beta = 8/3: the orbits born at the Hopf point of C+ (rho = 470/19) grow in
  // period as rho decreases to the homoclinic explosion, where both branches of W^u(0) return to
  // the origin (Sparrow 1982: rho_hom = 13.926...).
  const cont::testbed::Lorenz lorenz;
  const double sigma = 10.0, beta = 8.0 / 3.0;
  Vec p(3);
  p << sigma, 14.0, beta;

  // The homoclinic orbit: bracket by the fate of the x > 0 branch of W^u(0) (captured by C+
  // below rho_hom, thrown over to x < 0 above it), then the BVP (shift 0) from the bracket.
  cont::ConnectionSearch search;
  search.parameter = 1;
  search.source_guess = Vec::Zero(3);
  search.shift = Vec::Zero(3);
  search.manifold.orientation = Vec::Unit(3, 0);
  search.manifold.max_time = 200.0;
  search.fates = [beta](const cont::Saddle&, const cont::Saddle& target, const Vec& q) {
    cont::ManifoldFates f;
    const Vec scale = Vec::Ones(3);
    f.events.push_back(cont::reached_saddle("origin", target.x, 0.5, scale));
    f.target_event = 0;
    Vec c_plus(3);
    c_plus << std::sqrt(beta * (q[1] - 1)), std::sqrt(beta * (q[1] - 1)), q[1] - 1;
    f.events.push_back(
        cont::converged_to_equilibrium("captured by C+", c_plus, 0.5, scale, {}, -1));
    // x < -1, not x < 0: above rho_hom the returning orbit crosses x = 0 high above the
    // origin, before its passage near the origin that the gap measures.
    f.events.push_back(cont::crossed_boundary(
        "crossed to x < -1", [](const Vec& x) { return -x[0] - 1; }, +1));
    return f;
  };
  cont::BracketSettings bracket;
  bracket.tolerance = 1e-9;
  cont::ConnectionSettings settings;
  settings.endpoint_distance = 1e-4;
  const auto hom = cont::connection_threshold(lorenz, p, search, 13.5, 14.5, bracket, settings);
  const auto& br = hom.bracket.bracket;
  std::printf("rho_hom: bracket [%.10f, %.10f] (%d manifolds), BVP %.10f (T = %.2f)\n", br.lo,
              br.hi, br.evaluations, hom.parameter, hom.orbit.T);
  EXPECT_EQ(br.at_lo.side, -1);
  EXPECT_NEAR(hom.parameter, 0.5 * (br.lo + br.hi), 1e-7);
  EXPECT_LT(cont::connection_ends(lorenz, hom.orbit).end_distance, 1e-2);

  // The periodic family from the Hopf point, up to period 15.
  cont::EquilibriumSettings es;
  es.arclength.parameter_min = 0;
  es.arclength.parameter_max = 30;
  es.arclength.max_step = 0.5;
  Vec p0 = p;
  p0[1] = 0.5;
  const auto origin = cont::continue_equilibria(lorenz, Vec::Zero(3), p0, 1, es);
  const auto branch =
      cont::switch_branch(lorenz, origin, origin.special(cont::PointType::BranchPoint)[0], es);
  const auto hopf = branch.special(cont::PointType::Hopf);
  ASSERT_EQ(hopf.size(), 1u);
  cont::OrbitSettings os;
  os.arclength.parameter_min = 10.0;
  os.arclength.max_step = 4.0;
  os.arclength.max_points = 400;
  os.max_period = 15.0;
  os.compute_floquet = false;
  const auto family =
      cont::continue_orbits_from_hopf(lorenz, branch, hopf[0], cont::CollocationMesh(40, 4), os);
  const auto& last = family.orbits.back();
  std::printf("family: rho = %.10f at period %.2f\n", last.parameters[1], last.period);
  ASSERT_GT(last.period, 15.0) << family.stop_reason;
  // Near the homoclinic orbit rho - rho_hom ~ exp(-|mu_s| T) with the leading stable rate
  // beta = 8/3 of the origin: below 1e-17 at T = 15; what remains is the collocation error.
  EXPECT_NEAR(last.parameters[1], hom.parameter, 1e-6);
}

}  // namespace
