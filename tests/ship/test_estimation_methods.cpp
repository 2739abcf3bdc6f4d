// Estimation methods with closed forms or published values: Lamb's spheroid added mass,
// the Wageningen B-series quadratic fit, the power-law sectional area curve, the form
// coefficient regressions and the resistance polynomial fit.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ship/forces/resistance.hpp"
#include "ship/forces/surge_added_mass.hpp"
#include "ship/hull/form_coefficients.hpp"
#include "ship/hull/sectional_area_curve.hpp"
#include "ship/propulsion/wageningen_b.hpp"

namespace {

TEST(LambAddedMass, SphereIsOneHalf) {
  EXPECT_NEAR(ship::lamb_longitudinal_added_mass_coefficient(1.0), 0.5, 1e-15);
  // Near the sphere the series branch and the closed form meet (switch at e = 0.1): the step
  // across the switch equals the step of the same size just beside it (no jump).
  const double e_switch = 0.1, r = 1.0 / std::sqrt(1.0 - e_switch * e_switch), h = 1e-9 * r;
  const auto k1 = [](double ratio) {
    return ship::lamb_longitudinal_added_mass_coefficient(ratio);
  };
  const double across = k1(r + h) - k1(r - h), beside = k1(r + 3 * h) - k1(r + h);
  EXPECT_NEAR(across, beside, 1e-13);
  EXPECT_LT(across, 0.0);
}

TEST(LambAddedMass, LambsTable) {
  // Lamb, Hydrodynamics (1932), art. 373: k1 = 0.210 at a/b = 2 (printed to 3 decimals).
  EXPECT_NEAR(ship::lamb_longitudinal_added_mass_coefficient(2.0), 0.210, 0.0005);
  // Decreasing in the axis ratio.
  double previous = 0.5;
  for (double r = 1.25; r <= 20.0; r += 0.25) {
    const double k1 = ship::lamb_longitudinal_added_mass_coefficient(r);
    EXPECT_LT(k1, previous);
    previous = k1;
  }
}

TEST(LambAddedMass, SlenderLimit) {
  // e -> 1: alpha0 ~ 2 eps^2 (ln(2/eps) - 1), eps = b/a, so k1 ~ eps^2 (ln(2/eps) - 1) -> 0.
  for (double r : {1e3, 1e4}) {
    const double eps = 1.0 / r, asymptote = eps * eps * (std::log(2.0 / eps) - 1.0);
    EXPECT_NEAR(ship::lamb_longitudinal_added_mass_coefficient(r), asymptote, 1e-2 * asymptote);
  }
  EXPECT_LT(ship::lamb_longitudinal_added_mass_coefficient(1e4), 1e-7);
}

TEST(WageningenB, QuadraticFitReproducesTheSeries) {
  const ship::WageningenB b4_70{1.0, 0.70, 4};
  const double j0 = ship::wageningen_b_zero_thrust_advance_ratio(b4_70);
  EXPECT_NEAR(ship::wageningen_b_thrust_coefficient(b4_70, j0), 0.0, 1e-12);
  EXPECT_GT(j0, 0.9);  // zero thrust near J = P/D
  EXPECT_LT(j0, 1.2);
  const ship::ThrustCoefficientFit fit = ship::fit_wageningen_b_quadratic(b4_70);
  EXPECT_DOUBLE_EQ(fit.advance_ratio_max, j0);
  // The fit residual is what the fit reports, and it is small against K_T(0).
  double worst = 0.0;
  for (int i = 0; i <= 100; ++i) {
    const double j = j0 * i / 100.0;
    const double quad = fit.kt[0] + fit.kt[1] * j + fit.kt[2] * j * j;
    worst = std::max(worst, std::abs(quad - ship::wageningen_b_thrust_coefficient(b4_70, j)));
  }
  EXPECT_LE(worst, fit.max_abs_error * (1 + 1e-12));
  EXPECT_LT(fit.max_abs_error, 0.02 * ship::wageningen_b_thrust_coefficient(b4_70, 0.0));
  // K_T falls with J and rises with the pitch ratio over the range.
  const ship::WageningenB finer{0.8, 0.70, 4};
  for (int i = 1; i <= 10; ++i) {
    const double j = 0.08 * i;
    EXPECT_LT(ship::wageningen_b_thrust_coefficient(b4_70, j),
              ship::wageningen_b_thrust_coefficient(b4_70, j - 0.08));
    EXPECT_GT(ship::wageningen_b_thrust_coefficient(b4_70, j),
              ship::wageningen_b_thrust_coefficient(finer, j));
  }
}

TEST(FormCoefficients, Regressions) {
  // C_M = 1.006 - 0.0056 C_B^-3.56 and C_WP = (1 + 2 C_B)/3 at a few block coefficients.
  for (double cb : {0.5, 0.597, 0.7, 0.8}) {
    EXPECT_NEAR(ship::kerlen_midship_coefficient(cb), 1.006 - 0.0056 * std::pow(cb, -3.56), 1e-15);
    EXPECT_NEAR(ship::schneekluth_waterplane_coefficient(cb), (1 + 2 * cb) / 3, 1e-15);
  }
  EXPECT_EQ(ship::kerlen_midship_coefficient(1.0), 1.0);  // clipped: 1.0004 -> 1
}

TEST(PowerLawSections, MatchVolumePrismaticAndLcb) {
  ship::PowerLawSectionalAreaCurve spec;
  spec.length = 34.5;
  spec.breadth = 7.6;
  spec.draught_aft = 2.8;
  spec.draught_fore = 2.5;
  spec.volume = 414.8;
  spec.prismatic = 0.615;
  spec.waterplane = 0.73;
  spec.lcb = -1.31;
  double previous_lcb_error = 1.0;
  for (int n : {21, 41, 81, 161}) {
    const ship::GeneratedSections g = ship::generate_power_law_sections(spec, n);
    const ship::Hull& h = g.hull;
    EXPECT_NEAR(h.volume(), spec.volume, 1e-10 * spec.volume);
    // Continuous curve: C_P = (a_f + a_a)/2 with a = p/(p+1).
    const double af = g.exponent_fore / (1 + g.exponent_fore),
                 aa = g.exponent_aft / (1 + g.exponent_aft);
    EXPECT_NEAR(0.5 * (af + aa), spec.prismatic, 1e-12);
    // The station quadrature of the centroid converges to the LCB.
    const double lcb_error = std::abs(h.lcb() - spec.lcb);
    EXPECT_LT(lcb_error, previous_lcb_error + 1e-12) << n;
    previous_lcb_error = lcb_error;
    EXPECT_NEAR(h.x().front(), -0.5 * spec.length, 1e-12);
    EXPECT_NEAR(h.x().back(), 0.5 * spec.length, 1e-12);
    EXPECT_NEAR(h.draught().front(), spec.draught_aft, 1e-12);
    EXPECT_NEAR(h.draught().back(), spec.draught_fore, 1e-12);
  }
  EXPECT_LT(previous_lcb_error, 1e-3);
  // Fuller aft than forward when the LCB lies aft.
  const ship::GeneratedSections g = ship::generate_power_law_sections(spec, 41);
  EXPECT_GT(g.exponent_aft, g.exponent_fore);
  spec.lcb = 0.0;
  const ship::GeneratedSections symmetric = ship::generate_power_law_sections(spec, 41);
  EXPECT_NEAR(symmetric.exponent_aft, symmetric.exponent_fore, 1e-9);
  EXPECT_NEAR(symmetric.exponent_fore, spec.prismatic / (1 - spec.prismatic), 1e-9);
  // An LCB the family cannot reach is refused.
  spec.lcb = -0.45 * spec.length;
  EXPECT_THROW(ship::generate_power_law_sections(spec, 41), std::domain_error);
}

TEST(ResistanceFit, RecoversAnExactPolynomial) {
  const auto curve = [](double u) {
    return 1500.0 * u * u - 20.0 * u * u * u + 3.0 * std::pow(u, 5);
  };
  const ship::ResistanceFit fit = ship::fit_resistance_polynomial(curve, 1.0, 12.0, 6);
  const auto& r = fit.polynomial.coefficients();
  ASSERT_EQ(r.size(), 7u);
  EXPECT_EQ(r[0], 0.0);
  EXPECT_EQ(r[1], 0.0);
  EXPECT_NEAR(r[2], 1500.0, 1e-7 * 1500.0);
  EXPECT_NEAR(r[3], -20.0, 1e-6 * 1500.0);
  EXPECT_NEAR(r[4], 0.0, 1e-7 * 1500.0);
  EXPECT_NEAR(r[5], 3.0, 1e-8 * 1500.0);
  EXPECT_NEAR(r[6], 0.0, 1e-9 * 1500.0);
  EXPECT_LT(fit.max_relative_error, 1e-9);
  EXPECT_NEAR(fit.polynomial.derivative(4.0), 3000.0 * 4 - 60.0 * 16 + 15.0 * 256, 1e-6);
}

TEST(ResistanceFit, ChebyshevColumnsKeepDegreeTenExact) {
  // A degree-5 curve fitted by degree 10 over 0-20 m/s: the extra coefficients vanish to
  // round-off (monomial columns u^10 would leave the QR with a condition number near 1e12).
  const auto curve = [](double u) {
    return 1500.0 * u * u - 20.0 * u * u * u + 3.0 * std::pow(u, 5);
  };
  const ship::ResistanceFit fit = ship::fit_resistance_polynomial(curve, 1.0, 20.0, 10);
  EXPECT_EQ(fit.degree, 10);
  EXPECT_LT(fit.max_relative_error, 1e-10);
  EXPECT_NEAR(fit.polynomial.coefficients()[5], 3.0, 1e-6);
  EXPECT_NEAR(fit.polynomial.coefficients()[10], 0.0, 1e-12);
}

TEST(ResistanceFit, LowestDegreeWithinTheTolerance) {
  const auto quartic = [](double u) { return 1500.0 * u * u + 3.0 * std::pow(u, 4); };
  const auto fit = ship::fit_resistance_lowest_degree(quartic, 1.0, 12.0, 1e-6, 3, 10);
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->degree, 4);  // degree 3 misses 1e-6
  EXPECT_GT(ship::fit_resistance_polynomial(quartic, 1.0, 12.0, 3).max_relative_error, 1e-6);
  // A tolerance no degree meets: the fit with the smallest error, for the caller to warn about.
  const auto loose = ship::fit_resistance_lowest_degree(quartic, 1.0, 12.0, 0.0, 3, 3);
  ASSERT_TRUE(loose.has_value());
  EXPECT_EQ(loose->degree, 3);
  // A resistance that falls beyond 8.3 m/s: every close fit falls too, so none is taken.
  const auto falling = [](double u) { return 1000.0 * u * u - 80.0 * u * u * u; };
  EXPECT_FALSE(ship::fit_resistance_lowest_degree(falling, 1.0, 12.0, 0.05, 3, 10).has_value());
  EXPECT_TRUE(ship::positive_and_increasing(ship::Resistance({0.0, 0.0, 1.0}), 12.0));
  EXPECT_FALSE(ship::positive_and_increasing(ship::Resistance({0.0, 0.0, 1000.0, -80.0}), 12.0));
}

}  // namespace
