// The exact surf-riding threshold (heteroclinic connection of the surge model): against the
// pendulum through the scaling of a ship with linear resistance and speed-independent thrust,
// and beside the Melnikov approximation on a real ship.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "analyses/surf_riding/exact_threshold.hpp"
#include "analyses/surf_riding/melnikov.hpp"
#include "analyses/surf_riding/simulated_threshold.hpp"
#include "analyses/surf_riding/surge_balance.hpp"
#include "cont/connection/connection_solver.hpp"
#include "cont/testbed/models.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

namespace {

using cont::Vec;
constexpr double kPi = 3.14159265358979323846;

// A box barge with R = 2000 + 6000 u and K_T = 0.45 (k1 = k2 = 0): T = tau0 n^2, independent of
// the speed.
ship::Ship constant_thrust_barge() {
  const std::string text = R"(name = "constant-thrust-barge"
[particulars]
length_bp = 50.0
breadth = 10.0
depth = 4.0
draught = 2.5
[hull]
form = "box"
[resistance]
polynomial = [2000.0, 6000.0]
[propeller]
diameter = 2.0
kt = [0.45, 0.0, 0.0]
thrust_deduction = 0.15
wake_fraction = 0.10
[added_mass]
surge = 60000.0
)";
  return ship::parse_ship(text, "constant-thrust-barge.toml");
}

// g_c(a) of x'' + a x' + sin x = g by the engine (bracket, then BVP).
double pendulum_threshold(double a) {
  const cont::testbed::Pendulum pendulum;
  cont::ConnectionSearch search;
  search.parameter = 1;
  search.source_guess = Vec(2);
  search.source_guess << kPi - 0.1, 0.0;
  search.shift = Vec(2);
  search.shift << 2 * kPi, 0.0;
  search.manifold.orientation = Vec::Unit(2, 0);
  search.manifold.max_time = 2000.0;
  search.fates = [](const cont::Saddle&, const cont::Saddle& target, const Vec& p) {
    cont::ManifoldFates f;
    f.events.push_back(cont::reached_saddle("shifted saddle", target.x, 0.05, Vec::Ones(2)));
    f.target_event = 0;
    // Captured: turned back (v < 0) before the shifted saddle. Damping only lowers the energy
    // v^2/2 - cos x - g x, which started at the saddle's value, so a branch that turns can cross
    // neither barrier again (quicker than waiting for the weakly damped spiral to converge).
    // Counted outside the shifted saddle's neighbourhood only, so that the passage the gap
    // measures is complete.
    (void)p;
    const Vec t = target.x;
    f.events.push_back(cont::crossed_boundary(
        "captured: turned back",
        [t](const Vec& x) { return std::min(-x[1], (x - t).norm() - 0.05); }, -1));
    const double beyond = target.x[0] + 1.0;
    f.events.push_back(cont::crossed_boundary(
        "rotation", [beyond](const Vec& x) { return x[0] - beyond; }, +1));
    return f;
  };
  Vec p(2);
  p << a, 0.0;
  cont::BracketSettings b;
  b.tolerance = 1e-11;
  const double m = 4 * a / kPi;
  return cont::connection_threshold(pendulum, p, search, 0.6 * m, std::min(1.2 * m, 0.999), b)
      .parameter;
}

TEST(ExactThreshold, ConstantThrustLinearResistanceScalesToThePendulum) {
  // (m + m_x) u' = tau0 n^2 - R0 - R1 u - f sin(k xi), xi' = u - c. With y = -k xi and the time
  // omega t, omega^2 = k f / (m + m_x): y'' + a y' + sin y = g, a = R1 / ((m + m_x) omega),
  // g = (R(c) - tau0 n^2) / f, overtaken (rotating) for g > g_c(a). So the exact threshold is
  // tau0 n_cr^2 = R(c) - f g_c(a), and Fn_cr the Froude number of the calm-water speed at n_cr.
  const ship::Ship barge = constant_thrust_barge();
  const auto balance = analyses::surge_force_balance(barge);
  ASSERT_EQ(balance.thrust.tau1, 0.0);
  ASSERT_EQ(balance.thrust.tau2, 0.0);
  for (const auto& [r, h] : std::vector<std::pair<double, double>>{{1.2, 0.04}, {1.7, 0.1}}) {
    const auto wave = ship::RegularWave::from_ratios(barge.length(), r, h);
    const auto exact = analyses::exact_surf_riding_threshold(barge, wave);
    const double c = wave.celerity(), k = wave.wave_number();
    const double f = ship::surge_force_amplitude(barge, wave);
    const double omega = std::sqrt(k * f / balance.virtual_mass);
    const double a = 6000.0 / (balance.virtual_mass * omega);
    const double g_c = pendulum_threshold(a);
    const double n_cr = std::sqrt((balance.resistance(c) - f * g_c) / balance.thrust.tau0);
    const double fn_cr = balance.froude_number(balance.calm_water_speed(n_cr));
    const auto melnikov = analyses::melnikov_surf_riding_threshold(barge, wave);
    std::printf(
        "lambda/L = %.2f, H/lambda = %.2f: a = %.4f, g_c = %.10f; Fn_cr exact %.10f "
        "[%.10f, %.10f], via the pendulum %.10f, Melnikov %.10f\n",
        r, h, a, g_c, exact.fn_cr, exact.bracket_lo, exact.bracket_hi, fn_cr, melnikov.fn_cr);
    EXPECT_NEAR(exact.fn_cr, fn_cr, 1e-8);
    EXPECT_NEAR(exact.n_cr, n_cr, 1e-8 * n_cr);
    EXPECT_LE(exact.bracket_hi - exact.bracket_lo, 1e-9);
    EXPECT_NEAR(exact.fn_cr, 0.5 * (exact.bracket_lo + exact.bracket_hi), 1e-8);
    // The barge's wave force exceeds R(c) in these waves: no fold, equilibria at every rate.
    EXPECT_TRUE(std::isnan(exact.fn_existence));
    EXPECT_LT(exact.fn_cr, exact.fn_celerity);
    // g_c < 4a/pi (the pendulum's ratio falls below 1): the exact threshold lies above
    // Melnikov's (more thrust is needed to be captured).
    EXPECT_GT(exact.fn_cr, melnikov.fn_cr);
  }
}

TEST(ExactThreshold, PurseSeinerBesideMelnikov) {
  const ship::Ship seiner = ship::load_ship("a2-purse-seiner");
  for (double h : {0.03, 0.06, 0.1}) {
    const auto wave = ship::RegularWave::from_ratios(seiner.length(), 1.25, h);
    const auto exact = analyses::exact_surf_riding_threshold(seiner, wave);
    const auto melnikov = analyses::melnikov_surf_riding_threshold(seiner, wave);
    std::printf(
        "seiner lambda/L = 1.25, H/lambda = %.2f: Fn_cr exact %.10f [%.10f, %.10f] "
        "(%d manifolds, T = %.1f s), Melnikov %.10f, existence %.6f\n",
        h, exact.fn_cr, exact.bracket_lo, exact.bracket_hi, exact.manifolds, exact.truncation_time,
        melnikov.fn_cr, exact.fn_existence);
    EXPECT_NEAR(exact.fn_cr, 0.5 * (exact.bracket_lo + exact.bracket_hi), 1e-8);
    if (std::isfinite(exact.fn_existence)) {
      EXPECT_GT(exact.fn_cr, exact.fn_existence);
    }
    EXPECT_LT(exact.fn_cr, exact.fn_celerity);
    EXPECT_NEAR(exact.u_cr, ship::calm_water_speed(seiner, exact.n_cr), 1e-8 * exact.u_cr);
  }
}

}  // namespace

namespace {

TEST(SimulatedThreshold, AgreesWithTheExactThresholdToItsBisectionTolerance) {
  // (A third wave case, lambda/L = 1.5, H/lambda = 0.08, runs through the CLI in
  // tests/cli/test_cli_connection.cpp.)
  const ship::Ship seiner = ship::load_ship("a2-purse-seiner");
  analyses::SimulatedThresholdSettings settings;
  settings.tolerance = 1e-6;
  for (const auto& [r, h] : std::vector<std::pair<double, double>>{{1.0, 0.05}, {2.0, 0.06}}) {
    const auto wave = ship::RegularWave::from_ratios(seiner.length(), r, h);
    const auto exact = analyses::exact_surf_riding_threshold(seiner, wave);
    const auto sim = analyses::simulated_surf_riding_threshold(seiner, wave, settings);
    std::printf(
        "lambda/L = %.2f, H/lambda = %.2f: exact %.10f, simulation [%.10f, %.10f] "
        "(%d runs, %ld steps)\n",
        r, h, exact.fn_cr, sim.bracket_lo, sim.bracket_hi, sim.simulations, sim.steps);
    EXPECT_LE(sim.bracket_hi - sim.bracket_lo, 1e-6);
    // The simulation's bracket contains the exact value, up to the classification error of a
    // run that starts O(1e-10) from the threshold (integration tolerance).
    EXPECT_GE(exact.fn_cr, sim.bracket_lo - 1e-9);
    EXPECT_LE(exact.fn_cr, sim.bracket_hi + 1e-9);
  }
}

}  // namespace

namespace {

TEST(ExactThreshold, GridLineByContinuationEqualsSingleCases) {
  const ship::Ship seiner = ship::load_ship("a2-purse-seiner");
  const std::vector<double> steepness{0.03, 0.05, 0.07, 0.09};
  std::size_t failures = 0;
  const auto line = analyses::exact_surf_riding_line(seiner, 1.5, steepness, &failures);
  ASSERT_EQ(line.size(), steepness.size());
  EXPECT_EQ(failures, 0u);
  for (std::size_t j : {std::size_t{1}, std::size_t{3}}) {
    const auto single = analyses::exact_surf_riding_threshold(
        seiner, ship::RegularWave::from_ratios(seiner.length(), 1.5, steepness[j]));
    std::printf("H/lambda = %.3f: continued %.12f, single %.12f (bracket [%.12f, %.12f])\n",
                steepness[j], line[j].fn_cr, single.fn_cr, single.bracket_lo, single.bracket_hi);
    EXPECT_NEAR(line[j].fn_cr, single.fn_cr, 1e-8);
    EXPECT_TRUE(std::isnan(line[j].bracket_lo));
  }
  EXPECT_FALSE(std::isnan(line[0].bracket_lo));
}

}  // namespace
