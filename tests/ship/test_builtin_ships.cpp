// Built-in ships load, carry provenance for every coefficient, and give sensible numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ship/definition/ship_file.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

namespace {

TEST(BuiltinShips, Names) {
  const auto names = ship::builtin_ship_names();
  ASSERT_GE(names.size(), 5u);
  for (const char* n :
       {"a2-purse-seiner", "box-barge", "ittc-container", "son-nomoto-container", "wigley"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
}

TEST(BuiltinShips, A2ParticularsFromSeed001) {
  const ship::Ship s = ship::load_ship("a2-purse-seiner");
  EXPECT_EQ(s.source(), "builtin:a2-purse-seiner");
  EXPECT_DOUBLE_EQ(s.length(), 34.5);
  EXPECT_DOUBLE_EQ(s.breadth(), 7.6);
  EXPECT_DOUBLE_EQ(s.mass(), 425180.0);
  EXPECT_DOUBLE_EQ(s.draught(), 2.65);
  EXPECT_DOUBLE_EQ(s.water_density(), 1025.0);
  // The generated sections carry the displacement volume exactly and the LCB of the LCG.
  EXPECT_NEAR(s.hull().volume(), 425180.0 / 1025.0, 1e-9);
  EXPECT_NEAR(s.hull().lcb(), -1.31, 0.005);
  for (const auto& key :
       {"hull.sections", "resistance.polynomial[2]", "propeller.kt[0]", "propeller.wake_fraction",
        "propeller.thrust_deduction", "added_mass.surge", "particulars.midship_coefficient"}) {
    const ship::Coefficient* c = s.find_coefficient(key);
    ASSERT_NE(c, nullptr) << key;
    EXPECT_EQ(c->provenance, ship::Provenance::Estimated) << key;
    EXPECT_FALSE(c->method.empty()) << key;
  }
  EXPECT_EQ(s.find_coefficient("particulars.length_bp")->provenance, ship::Provenance::Given);
}

TEST(BuiltinShips, CalmWaterSpeedMonotoneInPropellerRate) {
  for (const auto& name : ship::builtin_ship_names()) {
    const ship::Ship s = ship::load_ship(name);
    // Up to Fn 0.5: within every ship's resistance fit (ittc-container's ends at 0.6).
    const double n_max = ship::propeller_rate_for_froude_number(s, 0.5);
    double previous = 0.0;
    for (double n = 0.05 * n_max; n <= n_max; n += 0.05 * n_max) {
      const double fn = ship::nominal_froude_number(s, n);
      EXPECT_GT(fn, previous) << name << " n = " << n;
      previous = fn;
    }
    // The seed papers' nominal range Fn 0.3-0.45 needs a few revolutions per second.
    const double n30 = ship::propeller_rate_for_froude_number(s, 0.30);
    const double n45 = ship::propeller_rate_for_froude_number(s, 0.45);
    EXPECT_GT(n30, 1.0) << name;
    EXPECT_LT(n45, 15.0) << name;
  }
}

}  // namespace

namespace {

// The A-2's estimated numbers, printed for the record (ctest --output-on-failure -V shows them),
// with order-of-magnitude checks of physical sense (not validation: the A-2's resistance and
// propeller are not published in our sources).
TEST(BuiltinShips, A2EstimatedNumbersForTheRecord) {
  const ship::Ship s = ship::load_ship("a2-purse-seiner");
  const double g = ship::kGravity, weight = s.mass() * g, sqrt_gl = std::sqrt(g * s.length());
  std::printf("A-2: m = %.0f kg, m_x = %.0f kg (m_x/m = %.4f)\n", s.mass(), s.surge_added_mass(),
              s.surge_added_mass() / s.mass());
  for (double fn : {0.2, 0.3, 0.4, 0.45, 0.6}) {
    const double u = fn * sqrt_gl;
    std::printf("A-2: Fn %.2f u = %.3f m/s R = %.1f kN  n = %.3f 1/s\n", fn, u,
                s.resistance()(u) / 1e3, ship::propeller_rate_for_froude_number(s, fn));
  }
  const auto& kt = s.propeller().kt();
  std::printf("A-2: K_T = %.5f %+.5f J %+.5f J^2, w_P = %.4f, t_P = %.4f, D = %.2f m\n", kt[0],
              kt[1], kt[2], s.propeller().wake_fraction(), s.propeller().thrust_deduction(),
              s.propeller().diameter());
  const auto wave = ship::RegularWave::from_ratios(s.length(), 1.5, 1 / 9.2);
  const double f = ship::surge_force_amplitude(s, wave);
  std::printf("A-2: f(lambda/L = 1.5, H/lambda = 1/9.2) = %.1f kN (f/W = %.4f), c = %.3f m/s\n",
              f / 1e3, f / weight, wave.celerity());

  EXPECT_GT(s.surge_added_mass() / s.mass(), 0.03);
  EXPECT_LT(s.surge_added_mass() / s.mass(), 0.12);
  const double r30 = s.resistance()(0.3 * sqrt_gl);
  EXPECT_GT(r30 / weight, 1e-3);
  EXPECT_LT(r30 / weight, 2e-2);
  const double n30 = ship::propeller_rate_for_froude_number(s, 0.3);
  EXPECT_GT(n30, 1.0);
  EXPECT_LT(n30, 10.0);
  const double j30 = s.propeller().advance_ratio(0.3 * sqrt_gl, n30);
  EXPECT_GT(s.propeller().thrust_coefficient(j30), 0.0);  // a working point below zero thrust
  // A steep wave of about the ship's length pushes with a good fraction of the ship's weight.
  EXPECT_GT(f / weight, 0.05);
  EXPECT_LT(f / weight, 0.5);
}

}  // namespace
