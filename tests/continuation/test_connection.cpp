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
