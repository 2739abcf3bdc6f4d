// The Ursell-Tasai multipole method for Lewis sections (libship/hydro/lewis_multipole.hpp)
// against the conformal-map limit, the low-frequency source limit, its own radiated energy,
// Frank's close-fit method on the same contours, convergence in the number of multipoles and
// the Kramers-Kronig relation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "cont/core/errors.hpp"
#include "ship/hull/lewis_section.hpp"
#include "ship/hydro/frank_close_fit.hpp"
#include "ship/hydro/lewis_multipole.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0, kG = 9.80665;
const double kInf = std::numeric_limits<double>::infinity();

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

// A fixed number of multipoles (no doubling), for the studies of the truncation.
ship::SectionHydrodynamics multipole(const ship::LewisSection& s, double omega, int terms = 12) {
  ship::LewisMultipoleSettings settings;
  settings.terms = terms;
  settings.max_terms = terms;
  return ship::lewis_multipole(s, omega, settings);
}

// omega from the nondimensional frequency nu b = omega^2 b / g.
double omega_at(double nu_b, double b) {
  return std::sqrt(nu_b * kG / b);
}

TEST(LewisMultipole, InfiniteFrequencyHeaveIsTheConformalMapLimit) {
  // omega -> inf: the free surface is a node and the heave potential of the Lewis form is that
  // of the doubled contour in infinite fluid, a finite series zeta^-1, zeta^-3 of the map:
  // exact with two terms, LewisSection::heave_added_mass (Lewis 1929).
  for (auto [b, d, sigma] : {std::array{2.0, 2.0, kPi / 4}, std::array{6.0, 5.0, 0.95},
                             std::array{8.0, 4.0, 0.80}, std::array{5.0, 6.0, 0.70}}) {
    const ship::LewisSection s = ship::lewis_section(b, d, sigma);
    const double exact = s.heave_added_mass(kRho);
    for (int terms : {2, 12}) {
      const auto c = multipole(s, kInf, terms);
      EXPECT_LT(relative(c.added_mass(1, 1), exact), 1e-12) << b << ' ' << d << ' ' << terms;
      EXPECT_EQ(c.damping(1, 1), 0.0);
    }
    // One term (zeta^-1 only) misses the a3 part unless a3 = 0.
    if (std::abs(s.a3) > 1e-3) {
      EXPECT_GT(relative(multipole(s, kInf, 1).added_mass(1, 1), exact), 1e-4);
    }
  }
}

TEST(LewisMultipole, SemicircleLimitsAndSymmetries) {
  // Low frequency: the section is a source of the flux B V it displaces, the wave amplitude per
  // unit heave tends to nu B and b33 to rho omega B^2 (B = 2R); the added mass grows like
  // ln(1/nu). High frequency: no waves, a33 -> rho pi R^2 / 2. A circle about its centre has
  // radial normals: roll makes no flow (a44 = b44 = a24 = 0).
  const double R = 1.0, B = 2 * R, m = kRho * kPi * R * R / 2;
  const ship::LewisSection circle = ship::lewis_section(R, R, kPi / 4);
  ASSERT_LT(std::abs(circle.a1) + std::abs(circle.a3), 1e-12);
  const auto lowest = multipole(circle, omega_at(1e-4, R));
  const auto low = multipole(circle, omega_at(1e-3, R));
  const auto mid = multipole(circle, omega_at(1.0, R));
  const auto high = multipole(circle, omega_at(50.0, R));
  const auto source_limit = [&](double nuR) { return kRho * omega_at(nuR, R) * B * B; };
  std::printf(
      "b33 / (rho omega B^2) at nu R = 1e-4, 1e-3: %.5f, %.5f; a33 / (rho pi R^2/2) %.3f, %.3f, "
      "%.4f at nu R = 1e-3, 1, 50\n",
      lowest.damping(1, 1) / source_limit(1e-4), low.damping(1, 1) / source_limit(1e-3),
      low.added_mass(1, 1) / m, mid.added_mass(1, 1) / m, high.added_mass(1, 1) / m);
  const double err_lowest = relative(lowest.damping(1, 1), source_limit(1e-4));
  const double err_low = relative(low.damping(1, 1), source_limit(1e-3));
  EXPECT_LT(err_lowest, 3e-3);
  EXPECT_LT(err_lowest, 0.3 * err_low);                    // the limit is approached as nu -> 0
  EXPECT_LT(low.damping(0, 0), 1e-3 * low.damping(1, 1));  // sway makes no waves as omega -> 0
  EXPECT_LT(high.damping(1, 1), 0.02 * mid.damping(1, 1));
  EXPECT_LT(relative(high.added_mass(1, 1), m), 0.02);
  EXPECT_GT(low.added_mass(1, 1), 2 * m);
  for (const auto* c : {&low, &mid, &high}) {
    EXPECT_LT(std::abs(c->added_mass(2, 2)), 1e-10 * m * R * R);
    EXPECT_LT(std::abs(c->damping(2, 2)), 1e-10 * m * R * R * c->frequency);
    EXPECT_LT(std::abs(c->added_mass(0, 2)), 1e-10 * m * R);
    EXPECT_EQ(c->added_mass(0, 1), 0.0);
  }
}

// The Lewis section's contour as close-fit offsets, n segments, keel and waterline exact.
ship::SectionContour lewis_contour(const ship::LewisSection& lewis, int n) {
  std::vector<double> y, depth;
  lewis.contour(n + 1, y, depth);
  ship::SectionContour c;
  for (int k = 0; k <= n; ++k) c.emplace_back(k == 0 ? 0.0 : y[k], k == n ? 0.0 : -depth[k]);
  return c;
}

// Scale of coefficient (k, j): rho b^2 times b for each roll index (times omega for damping).
double coefficient_scale(const ship::LewisSection& s, int k, int j) {
  const double b = s.half_breadth;
  return kRho * b * b * (k == 2 ? b : 1.0) * (j == 2 ? b : 1.0);
}

// Published intermediate values: the heave added mass and damping of a semicircle of radius R
// plotted in Faltinsen (1990), Sea Loads on Ships and Offshore Structures, ch. 3 (the classical
// curves of Ursell 1949, Frank 1967, Vugts 1968), as read from that figure and fitted over
// x = omega^2 R / g by Bielicki (github.com/pciuh/hydcoef, adm_approx.c, dam_approx.c, 2024):
//   a33 / (rho pi R^2 / 2) = 0.31969453 e^{0.60779994 x} / x^0.59697270,
//   b33 / (rho omega pi R^2 / 2) = 2.31912227 e^{-1.85300997 x^0.76217309}.
// Tolerance 0.05 in both coefficients, set before the comparison: reading a printed graph to a
// fortieth of its axis, plus the fit. Both of our methods (Ursell's multipoles, Frank's
// close-fit with 24 segments a side, below its first irregular frequency near x = 1.8).
TEST(LewisMultipole, SemicircleAgreesWithThePublishedCurves) {
  const double R = 1.0, area = kPi * R * R / 2;
  const ship::LewisSection circle = ship::lewis_section(R, R, kPi / 4);
  const auto contour = ship::semicircle_contour(R, 24);
  double worst = 0.0;
  for (double x : {0.25, 0.5, 0.75, 1.0, 1.25, 1.5}) {
    const double omega = std::sqrt(x * kG / R);
    const double a_pub = 0.31969453 * std::exp(0.60779994 * x) / std::pow(x, 0.59697270);
    const double b_pub = 2.31912227 * std::exp(-1.85300997 * std::pow(x, 0.76217309));
    const auto m = multipole(circle, omega);
    const auto f = ship::frank_close_fit(contour, omega);
    const double am = m.added_mass(1, 1) / (kRho * area),
                 bm = m.damping(1, 1) / (kRho * omega * area);
    const double af = f.added_mass(1, 1) / (kRho * area),
                 bf = f.damping(1, 1) / (kRho * omega * area);
    std::printf(
        "[ figures ] semicircle x = %.2f: a33 published %.3f, multipole %.3f, close-fit %.3f;"
        " b33 published %.3f, multipole %.3f, close-fit %.3f\n",
        x, a_pub, am, af, b_pub, bm, bf);
    for (double d : {am - a_pub, af - a_pub, bm - b_pub, bf - b_pub})
      worst = std::max(worst, std::abs(d));
    EXPECT_NEAR(am, a_pub, 0.05) << x;
    EXPECT_NEAR(af, a_pub, 0.05) << x;
    EXPECT_NEAR(bm, b_pub, 0.05) << x;
    EXPECT_NEAR(bf, b_pub, 0.05) << x;
  }
  std::printf("[ figures ] semicircle against the published curves: worst difference %.3f\n",
              worst);
}

TEST(LewisMultipole, AgreesWithCloseFitOnLewisForms) {
  // Frank's close-fit method on the Lewis contour, Richardson-extrapolated from 32 and 64
  // segments a side (first order: 2 a(64) - a(32)), against 16 multipoles; all seven
  // coefficients a, b of (22, 33, 44, 24), scaled by rho b^2 (x b per roll index, x omega for
  // damping), over nu b = 0.1..2.5. Where the close-fit system is nearly singular (reciprocal
  // condition < 0.05 for the mode's parity: its irregular frequencies, which the multipole
  // expansion does not have) the point is skipped; the disagreement there reaches 1e-2.
  // Away from them the close-fit itself still moves by up to 5e-3 between 32 and 64 segments;
  // the extrapolation removes most of that. The multipoles must also lie closer to the
  // 64-segment than to the 32-segment close-fit (close-fit converges towards them).
  struct Form {
    double H0, sigma;
  };
  double worst = 0.0;
  int compared = 0, skipped = 0;
  for (Form f :
       {Form{1.0, kPi / 4}, Form{2.0, 0.9}, Form{2.0, 0.7}, Form{1.25, 0.9}, Form{1.25, 0.7}}) {
    const double d = 4.0, b = f.H0 * d;
    const ship::LewisSection s = ship::lewis_section(b, d, f.sigma);
    ASSERT_FALSE(s.adjusted);
    const auto c32 = lewis_contour(s, 32), c64 = lewis_contour(s, 64);
    double worst_form = 0.0;
    for (double nub : {0.1, 0.25, 0.5, 0.75, 1.0, 1.25, 1.5, 1.75, 2.0, 2.5}) {
      const double w = omega_at(nub, b);
      const auto L = multipole(s, w, 16);
      const auto f32 = ship::frank_close_fit(c32, w), f64 = ship::frank_close_fit(c64, w);
      double err32 = 0.0, err64 = 0.0;
      for (int j = 0; j < 3; ++j)
        for (int k = j; k < 3; ++k) {
          if ((j == 1) != (k == 1)) continue;  // heave does not couple
          if (f64.reciprocal_condition[j] < 0.05) {
            ++skipped;
            continue;
          }
          const double S = coefficient_scale(s, k, j);
          const double a = 2 * f64.added_mass(k, j) - f32.added_mass(k, j);
          const double bb = 2 * f64.damping(k, j) - f32.damping(k, j);
          const double e = std::max(std::abs(L.added_mass(k, j) - a) / S,
                                    std::abs(L.damping(k, j) - bb) / (S * w));
          worst_form = std::max(worst_form, e);
          EXPECT_LT(e, 1.5e-3) << f.H0 << ' ' << f.sigma << ' ' << nub << ' ' << k << j;
          err32 += std::abs(L.added_mass(k, j) - f32.added_mass(k, j)) / S;
          err64 += std::abs(L.added_mass(k, j) - f64.added_mass(k, j)) / S;
          ++compared;
        }
      EXPECT_LT(err64, err32) << f.H0 << ' ' << f.sigma << ' ' << nub;
      if (nub == 1.0)
        std::printf(
            "H0 %.2f sigma %.2f nu b = 1: a33 %.4f (close-fit %.4f) b33 %.4f (%.4f) a22 %.4f "
            "(%.4f) b22 %.4f (%.4f) a44 %.4f (%.4f) a24 %.4f (%.4f)\n",
            f.H0, f.sigma, L.added_mass(1, 1) / coefficient_scale(s, 1, 1),
            (2 * f64.added_mass(1, 1) - f32.added_mass(1, 1)) / coefficient_scale(s, 1, 1),
            L.damping(1, 1) / (coefficient_scale(s, 1, 1) * w),
            (2 * f64.damping(1, 1) - f32.damping(1, 1)) / (coefficient_scale(s, 1, 1) * w),
            L.added_mass(0, 0) / coefficient_scale(s, 0, 0),
            (2 * f64.added_mass(0, 0) - f32.added_mass(0, 0)) / coefficient_scale(s, 0, 0),
            L.damping(0, 0) / (coefficient_scale(s, 0, 0) * w),
            (2 * f64.damping(0, 0) - f32.damping(0, 0)) / (coefficient_scale(s, 0, 0) * w),
            L.added_mass(2, 2) / coefficient_scale(s, 2, 2),
            (2 * f64.added_mass(2, 2) - f32.added_mass(2, 2)) / coefficient_scale(s, 2, 2),
            L.added_mass(0, 2) / coefficient_scale(s, 0, 2),
            (2 * f64.added_mass(0, 2) - f32.added_mass(0, 2)) / coefficient_scale(s, 0, 2));
    }
    std::printf("H0 %.2f sigma %.2f: largest scaled difference to extrapolated close-fit %.1e\n",
                f.H0, f.sigma, worst_form);
    worst = std::max(worst, worst_form);
  }
  std::printf(
      "compared %d coefficient pairs, skipped %d near close-fit irregular frequencies, "
      "largest difference %.1e\n",
      compared, skipped, worst);
  EXPECT_GT(compared, 9 * skipped);  // the skipping does not empty the test
}

TEST(LewisMultipole, ConvergesWithTheNumberOfMultipoles) {
  // Against 40 multipoles, N = 2, 4, 8, 16: the error falls at every doubling. It falls
  // algebraically (about N^-2), not geometrically: the potential is not analytic where the hull
  // meets the free surface (the local solution there has r^2 log r terms), which limits the
  // decay of the multipole coefficients.
  const ship::LewisSection s = ship::lewis_section(6.0, 4.0, 0.8);
  for (double nub : {0.3, 1.0, 2.0}) {
    const double w = omega_at(nub, s.half_breadth);
    const auto ref = multipole(s, w, 40);
    double previous = std::numeric_limits<double>::infinity();
    for (int n : {2, 4, 8, 16}) {
      const auto c = multipole(s, w, n);
      double e = 0.0;
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          const double S = coefficient_scale(s, k, j);
          e = std::max({e, std::abs(c.added_mass(k, j) - ref.added_mass(k, j)) / S,
                        std::abs(c.damping(k, j) - ref.damping(k, j)) / (S * w)});
        }
      std::printf("nu b %.1f, N = %2d: largest scaled change to N = 40 %.2e\n", nub, n, e);
      EXPECT_LT(e, 0.7 * previous) << nub << ' ' << n;
      previous = e;
    }
    EXPECT_LT(previous, 1e-4) << nub;
  }
}

TEST(LewisMultipole, DampingFromPressuresEqualsDampingFromRadiatedEnergy) {
  // Only the singularity radiates: b_jj = rho g^2 A_j^2 / omega^3 from its strength alone,
  // against b_jj from the pressure integral of the whole potential; the two agree to the
  // truncation error, which falls with the number of multipoles. Roll, whose damping is small
  // for the fuller forms, in the scale rho b^4 omega.
  for (auto [b, d, sigma] : {std::array{1.0, 1.0, kPi / 4}, std::array{8.0, 4.0, 0.9},
                             std::array{5.0, 4.0, 0.7}, std::array{4.0, 6.0, 0.8}}) {
    const ship::LewisSection s = ship::lewis_section(b, d, sigma);
    for (double nub : {0.2, 1.0, 2.2}) {
      const double w = omega_at(nub, b);
      const auto coarse = multipole(s, w, 4), fine = multipole(s, w, 16);
      for (int mode : {0, 1}) {
        EXPECT_LT(fine.energy_mismatch(mode), 5e-4) << b << ' ' << d << ' ' << nub << ' ' << mode;
        EXPECT_LT(fine.energy_mismatch(mode), coarse.energy_mismatch(mode)) << b << ' ' << nub;
      }
      const double roll_scale = coefficient_scale(s, 2, 2) * w;
      const double roll_fine = std::abs(fine.damping(2, 2) - fine.energy_damping[2]);
      const double roll_coarse = std::abs(coarse.damping(2, 2) - coarse.energy_damping[2]);
      EXPECT_LT(roll_fine, 1e-4 * roll_scale) << b << ' ' << d << ' ' << nub;
      if (roll_coarse > 1e-10 * roll_scale) {
        EXPECT_LT(roll_fine, roll_coarse);
      }
      std::printf(
          "b %.0f d %.0f sigma %.2f nu b %.1f: energy mismatch sway %.1e heave %.1e, roll "
          "%.1e (scaled)\n",
          b, d, sigma, nub, fine.energy_mismatch(0), fine.energy_mismatch(1),
          std::abs(fine.damping(2, 2) - fine.energy_damping[2]) / roll_scale);
    }
  }
}

TEST(LewisMultipole, AddedMassFollowsFromDampingByKramersKronig) {
  // Causality (Kotik & Mangulis 1962; Ogilvie 1964), as in the close-fit test:
  //   a(omega) - a(inf) = (2/pi) int_0^inf (b(w) - b(omega)) / (w^2 - omega^2) dw,
  // midpoint rule on m frequencies up to nu b = 40, the b(omega) part of the tail in closed
  // form. Free of irregular frequencies, the multipole damping is smooth and the error falls
  // with m (heave; the close-fit damping, with its spikes, gets to 2e-2 only). Heave: b33 beyond nu
  // b = 40 is below 1e-3 of its peak and neglected. Sway: the Lewis forms are wall-sided at the
  // waterline, and a swaying wall keeps radiating at high frequency (the wave amplitude ratio tends
  // to a constant, about 2.1 here), so b22 ~ rho g^2 A^2 / w^3 and its tail, b22(w_max) w_max^3
  // int_w_max^inf w^-5 dw, is added; the short waves and the waterline singularity of a22(inf) need
  // more multipoles (24 on the grid, 64 for a22(inf), whose change from 32 to 64 terms is 2e-4).
  struct Case {
    ship::LewisSection s;
    int mode, terms, terms_at_infinity;
  };
  for (const Case& c : {Case{ship::lewis_section(6.0, 4.0, 0.85), 1, 8, 8},
                        Case{ship::lewis_section(2.0, 2.0, kPi / 4), 1, 8, 8},
                        Case{ship::lewis_section(6.0, 4.0, 0.85), 0, 24, 64}}) {
    const double b = c.s.half_breadth;
    const int j = c.mode;
    const double w_max = omega_at(40.0, b);
    const double a_inf = multipole(c.s, kInf, c.terms_at_infinity).added_mass(j, j);
    const double tail = j == 0 ? multipole(c.s, w_max, c.terms).damping(j, j) / (4.0 * w_max) : 0.0;
    const auto grid = [&](int m) {
      std::vector<double> d(m);
      for (int i = 0; i < m; ++i)
        d[i] = multipole(c.s, (i + 0.5) * w_max / m, c.terms).damping(j, j);
      return d;
    };
    const std::vector<double> b200 = grid(200), b400 = grid(400);
    const auto kramers_kronig = [&](const std::vector<double>& d, double w0, double d0) {
      const int m = static_cast<int>(d.size());
      const double dw = w_max / m;
      double integral = tail - d0 / (2.0 * w0) * std::log((w_max + w0) / (w_max - w0));
      for (int i = 0; i < m; ++i) {
        const double w = (i + 0.5) * dw;
        integral += (d[i] - d0) / (w * w - w0 * w0) * dw;
      }
      return a_inf + 2.0 / kPi * integral;
    };
    for (double nub : {0.3, 1.0}) {
      const double w0 = omega_at(nub, b);
      const auto direct = multipole(c.s, w0, c.terms);
      const double coarse =
          relative(kramers_kronig(b200, w0, direct.damping(j, j)), direct.added_mass(j, j));
      const double fine =
          relative(kramers_kronig(b400, w0, direct.damping(j, j)), direct.added_mass(j, j));
      std::printf("b %.0f d %.0f mode %d nu b %.1f: Kramers-Kronig off by %.2e (200), %.2e (400)\n",
                  b, c.s.draught, c.mode, nub, coarse, fine);
      // Below 1e-4 the grid has converged to the floor of the multipole truncation (sway).
      if (coarse > 1e-4) {
        EXPECT_LT(fine, coarse);
      }
      EXPECT_LT(fine, 2e-4);
    }
  }
}

TEST(LewisMultipole, AddsMultipolesWhereTheMapIsNearlySingular) {
  // A slender deep form, b/d = 0.1, sigma = 2/3 (the end stations of the Wigley hull): the zeros
  // of W' lie at |zeta| = 0.96, just inside the hull circle, and 12 multipoles give a sway added
  // mass far too small (the energy balance fails by a factor 20). The default settings double
  // the terms until the energy balance holds and then agree with close-fit on the Lewis contour
  // (extrapolated from 64 and 128 segments).
  const ship::LewisSection s = ship::lewis_section(0.6, 6.0, 2.0 / 3.0);
  ASSERT_FALSE(s.adjusted);
  const double w = 0.9, l = s.draught;
  const auto c64 = ship::frank_close_fit(lewis_contour(s, 64), w);
  const auto c128 = ship::frank_close_fit(lewis_contour(s, 128), w);
  const auto twelve = multipole(s, w, 12);
  const auto adaptive = ship::lewis_multipole(s, w);
  std::printf(
      "b/d = 0.1: a22 with 12 multipoles %.4g, with %d %.4g, close-fit %.4g [kg/m]; "
      "energy mismatch %.1e -> %.1e\n",
      twelve.added_mass(0, 0), adaptive.multipole_terms, adaptive.added_mass(0, 0),
      2 * c128.added_mass(0, 0) - c64.added_mass(0, 0), twelve.energy_mismatch(0),
      adaptive.energy_mismatch(0));
  EXPECT_GT(twelve.energy_mismatch(0), 1.0);
  EXPECT_GT(adaptive.multipole_terms, 12);
  EXPECT_LT(adaptive.energy_mismatch(0), 1e-3);
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) {
      const double S = kRho * l * l * (k == 2 ? l : 1.0) * (j == 2 ? l : 1.0);
      EXPECT_NEAR(adaptive.added_mass(k, j), 2 * c128.added_mass(k, j) - c64.added_mass(k, j),
                  1e-3 * S)
          << k << j;
      EXPECT_NEAR(adaptive.damping(k, j), 2 * c128.damping(k, j) - c64.damping(k, j), 1e-3 * S * w)
          << k << j;
    }
  // An ordinary form needs no more than the 12 it starts with at this frequency.
  EXPECT_EQ(ship::lewis_multipole(ship::lewis_section(6.0, 4.0, 0.85), w).multipole_terms, 12);
}

TEST(LewisMultipole, InvalidInputThrows) {
  const ship::LewisSection s = ship::lewis_section(4.0, 3.0, 0.8);
  EXPECT_THROW(ship::lewis_multipole(s, 0.0), cont::InputError);
  EXPECT_THROW(ship::lewis_multipole(s, -1.0), cont::InputError);
  EXPECT_THROW(ship::lewis_multipole(ship::lewis_section(0.0, 3.0, 0.8), 1.0), cont::InputError);
  ship::LewisMultipoleSettings none;
  none.terms = 0;
  EXPECT_THROW(ship::lewis_multipole(s, 1.0, none), cont::InputError);
  ship::LewisMultipoleSettings few;
  few.terms = 8;
  few.collocation_points = 5;
  EXPECT_THROW(ship::lewis_multipole(s, 1.0, few), cont::InputError);
}

}  // namespace
