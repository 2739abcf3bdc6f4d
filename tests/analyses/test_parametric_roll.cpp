// Parametric roll analyses: the Mathieu monodromy (order, Liouville, against the collocation
// Floquet solver), the undamped transition curves against their series, the damped threshold
// M = 4 alpha / omega, the traced tongue boundaries, averaged against exact steady amplitudes,
// and the amplitude map's effective wave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "analyses/parametric_roll/mathieu_monodromy.hpp"
#include "analyses/parametric_roll/roll_amplitude_map.hpp"
#include "analyses/parametric_roll/stability_chart.hpp"
#include "analyses/parametric_roll/steady_amplitude.hpp"
#include "cont/periodic/orbit_continuation.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/models/roll_1dof.hpp"
#include "ship/models/roll_1dof_averaged.hpp"

namespace {

using cont::Mat;
using cont::Vec;
using ship::Roll1Dof;
constexpr double kPi = 3.14159265358979323846;

ship::RollCoefficients coefficients(double omega, double alpha, double c2, double M, double beta) {
  ship::RollCoefficients c;
  c.natural_frequency = omega;
  c.damping = alpha;
  c.quadratic_damping = c2;
  c.gm_variation = M;
  c.gz_cubic = beta;
  return c;
}

TEST(MathieuMonodromy, SixthOrderLiouvilleAndAgreesWithCollocationFloquet) {
  const double omega = 0.85, alpha = 0.03;
  for (const auto& [nu, M] : {std::pair{1.02, 0.4}, std::pair{0.8, 0.2}, std::pair{0.5, 0.6}}) {
    const Eigen::Matrix2d ref = analyses::mathieu_monodromy(nu, M, omega, alpha, 4000);
    std::vector<double> err;
    for (int steps : {20, 40, 80}) {
      const Eigen::Matrix2d P = analyses::mathieu_monodromy(nu, M, omega, alpha, steps);
      err.push_back((P - ref).cwiseAbs().maxCoeff());
      // Liouville: det Phi = exp(-2 alpha T_e) to rounding, at any step count.
      EXPECT_NEAR(P.determinant(), std::exp(-2 * alpha * kPi / (nu * omega)), 1e-14);
    }
    const double order = std::log2(err[1] / err[2]);
    std::printf("  Magnus nu %.2f M %.2f: errors %.2e %.2e %.2e, order %.2f\n", nu, M, err[0],
                err[1], err[2], order);
    EXPECT_NEAR(order, 6.0, 0.4);

    // Independent method: Floquet multipliers of the zero orbit of the linear Roll1Dof by the
    // periodic-Schur solver on its collocation Jacobian.
    Roll1Dof linear(coefficients(omega, alpha, 0.0, M, 0.0));
    Vec p = linear.parameters().defaults();
    p[Roll1Dof::kTuning] = nu;
    cont::PeriodicOrbit zero;
    zero.mesh = cont::CollocationMesh(60, 5);
    zero.values = Mat::Zero(2, zero.mesh.points());
    zero.period = *linear.forcing_period(p);
    zero.parameters = p;
    zero.shift = Vec::Zero(2);
    const auto floquet = cont::floquet_multipliers(linear, zero);
    const auto s = analyses::upright_stability(nu, M, omega, alpha);
    for (int i = 0; i < 2; ++i) {
      double best = 1e9;
      for (int j = 0; j < 2; ++j)
        best = std::min(best, std::abs(floquet.values[j] - s.multipliers[i]));
      EXPECT_LT(best, 1e-8) << "nu " << nu << " M " << M;
    }
    EXPECT_EQ(floquet.unstable, s.unstable ? 1 : 0);
  }
}

// The boundary a(q) of the undamped Mathieu equation y'' + (a - 2 q cos 2 tau) y = 0 on the
// line of constant q, found from eq. (4.1): with tau = w_e t / 2, eq. (4.1) (alpha = 0) reads
// y'' + (1/nu^2)(1 + M cos 2 tau) y = 0, i.e. a = 1/nu^2 and q = -a M / 2 (the sign of q only
// shifts tau by pi/2), so nu = a^(-1/2), M = 2 |q| / a.
double exact_boundary(int tongue, double q, double a_guess, double width) {
  analyses::MonodromySettings fine;
  fine.steps_per_radian = 40;
  const auto g = [&](double a) {
    const double nu = 1 / std::sqrt(a), M = 2 * q / a;
    return analyses::tongue_function(tongue, nu, M, 1.0, 0.0, fine.steps(nu, M));
  };
  double lo = a_guess - width, hi = a_guess + width;
  double glo = g(lo), ghi = g(hi);
  EXPECT_LT(glo * ghi, 0.0) << "no sign change around a = " << a_guess;
  for (int i = 0; i < 100 && hi - lo > 1e-15; ++i) {
    const double mid = 0.5 * (lo + hi), gm = g(mid);
    ((gm > 0) == (glo > 0) ? lo : hi) = mid;
    if ((gm > 0) == (glo > 0)) glo = gm;
  }
  return 0.5 * (lo + hi);
}

TEST(MathieuTransitionCurves, UndampedBoundariesMatchTheSmallQSeries) {
  // Abramowitz & Stegun 20.2.25 (McLachlan 1947):
  //   a1 = 1 + q - q^2/8 - q^3/64 - q^4/1536 + 11 q^5/36864
  //   b1 = 1 - q - q^2/8 + q^3/64 - q^4/1536 - 11 q^5/36864
  //   a2 = 4 + 5 q^2/12 - 763 q^4/13824 + 1002401 q^6/79626240
  //   b2 = 4 - q^2/12 + 5 q^4/13824 + O(q^6)
  // The exact boundary must differ from the series truncated before the last term by that term
  // (ratio -> 1 as q -> 0). b2's q^6 coefficient is ~4e-6: below the root's accuracy (1e-12)
  // for q < 0.2, so b2 is checked to be within 1e-10 of its series through q^4.
  for (double q : {0.16, 0.08, 0.04, 0.02}) {
    const double q2 = q * q, q3 = q2 * q, q4 = q2 * q2, q5 = q4 * q, q6 = q4 * q2;
    struct Case {
      int tongue;
      double truncated, next;
    };
    std::vector<Case> cases = {{1, 1 + q - q2 / 8 - q3 / 64 - q4 / 1536, 11 * q5 / 36864},
                               {1, 1 - q - q2 / 8 + q3 / 64 - q4 / 1536, -11 * q5 / 36864}};
    if (q >= 0.08)
      cases.push_back({2, 4 + 5 * q2 / 12 - 763 * q4 / 13824, 1002401 * q6 / 79626240});
    for (const Case& c : cases) {
      const double a = exact_boundary(c.tongue, q, c.truncated, 0.2 * q2 + 1e-6);
      const double ratio = (a - c.truncated) / c.next;
      std::printf("  tongue %d q %.2f: a = %.15f, (a - series) / next term = %.4f\n", c.tongue, q,
                  a, ratio);
      EXPECT_NEAR(ratio, 1.0, q < 0.05 ? 0.06 : 0.25) << "tongue " << c.tongue << " q " << q;
    }
    const double b2 = 4 - q2 / 12 + 5 * q4 / 13824;
    const double a = exact_boundary(2, q, b2, 0.2 * q2 + 1e-6);
    std::printf("  tongue 2 q %.2f: a = %.15f, a - series through q^4 = %.2e\n", q, a, a - b2);
    EXPECT_NEAR(a, b2, 1e-10) << "b2, q " << q;
  }
}

TEST(DampedMathieu, ThresholdAtExactTuningTendsTo4AlphaOverOmega) {
  // First-order averaging: at nu = 1 the upright state is unstable iff M > 4 alpha / omega. The
  // exact Floquet threshold differs at second order: y = exp(-c tau / 2) z turns the damped
  // Mathieu equation into the undamped one with a' = 1 - c^2/4, and the growth rate on the
  // tongue's centre line is q/2 + O(q^3) at a distance O(q^2) from it, so M_c = (4 alpha/omega)
  // (1 + O((alpha/omega)^2)).
  const double omega = 0.85;
  std::vector<double> ratios = {0.04, 0.02, 0.01, 0.005}, rel;
  for (double r : ratios) {
    const double alpha = r * omega;
    const double Mc = analyses::threshold_at_tuning(1, 1.0, omega, alpha, 1.0);
    rel.push_back(Mc / (4 * alpha / omega) - 1);
    // The boundary really is there: just above unstable, just below stable.
    EXPECT_TRUE(analyses::upright_stability(1.0, Mc * (1 + 1e-6), omega, alpha).unstable);
    EXPECT_FALSE(analyses::upright_stability(1.0, Mc * (1 - 1e-6), omega, alpha).unstable);
  }
  for (std::size_t i = 0; i + 1 < ratios.size(); ++i) {
    const double order = std::log2(rel[i] / rel[i + 1]);
    std::printf("  alpha/omega %.4f: M_c / (4 alpha/omega) - 1 = %.4e (order %.3f)\n", ratios[i],
                rel[i], order);
    EXPECT_NEAR(order, 2.0, 0.1);
  }
  EXPECT_LT(std::abs(rel.back()), 1e-4);
}

TEST(StabilityChart, TracedBoundariesEncloseTheUnstableCells) {
  const double omega = 0.85, alpha = 0.03 * omega;
  analyses::StabilityChartSettings s;
  const auto curves = analyses::tongue_boundaries(omega, alpha, 0.4, 3.0, 1.0, s);
  // Principal and second tongues reach below M = 1 at this damping.
  const analyses::TongueBoundary* principal = nullptr;
  for (const auto& c : curves) {
    EXPECT_LT(c.max_residual, 1e-9) << "tongue " << c.tongue;
    if (c.tongue == 1) principal = &c;
  }
  ASSERT_NE(principal, nullptr);
  ASSERT_TRUE(principal->has_tip);
  // The tip is the lowest M of the tongue: the threshold at the tip's tuning equals it, and the
  // threshold a little to either side is higher.
  const double nu_tip = 0.5 * principal->tip_frequency_ratio, M_tip = principal->tip_gm_variation;
  // (to the Magnus error: the trace and threshold_at_tuning use different step counts)
  EXPECT_NEAR(analyses::threshold_at_tuning(1, nu_tip, omega, alpha, 1.0), M_tip, 1e-8);
  EXPECT_GT(analyses::threshold_at_tuning(1, nu_tip + 0.01, omega, alpha, 1.0), M_tip);
  EXPECT_GT(analyses::threshold_at_tuning(1, nu_tip - 0.01, omega, alpha, 1.0), M_tip);
  EXPECT_NEAR(M_tip, 4 * alpha / omega, 0.01 * 4 * alpha / omega);
  std::printf("  principal tongue tip: w_e/omega = %.8f, M = %.8f (4 alpha/omega = %.8f)\n",
              principal->tip_frequency_ratio, M_tip, 4 * alpha / omega);

  // Grid cells against the curves: along the line M = 0.5 the unstable cells lie exactly
  // between consecutive boundary crossings of the same tongue.
  std::vector<double> ratio, gm = {0.5};
  for (int i = 0; i <= 520; ++i) ratio.push_back(0.4 + 2.6 * i / 520.0);
  const auto grid = analyses::upright_stability_grid(omega, alpha, ratio, gm, s);
  std::vector<double> crossings;
  for (const auto& c : curves)
    for (std::size_t k = 0; k + 1 < c.gm_variation.size(); ++k)
      if ((c.gm_variation[k] - 0.5) * (c.gm_variation[k + 1] - 0.5) <= 0.0 &&
          c.gm_variation[k] != c.gm_variation[k + 1]) {
        const double t = (0.5 - c.gm_variation[k]) / (c.gm_variation[k + 1] - c.gm_variation[k]);
        crossings.push_back(c.frequency_ratio[k] +
                            t * (c.frequency_ratio[k + 1] - c.frequency_ratio[k]));
      }
  std::sort(crossings.begin(), crossings.end());
  ASSERT_GE(crossings.size(), 4u);
  ASSERT_EQ(crossings.size() % 2, 0u);
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    bool inside = false;
    double nearest = 1e9;
    for (std::size_t k = 0; k < crossings.size(); ++k) {
      nearest = std::min(nearest, std::abs(ratio[i] - crossings[k]));
      if (k % 2 == 0 && ratio[i] > crossings[k] && ratio[i] < crossings[k + 1]) inside = true;
    }
    if (nearest < 1e-4) continue;  // a cell on the curve itself
    EXPECT_EQ(grid.unstable[i] == 1.0, inside) << "w_e/omega = " << ratio[i];
  }

  // Threads split rows deterministically: identical results.
  std::vector<double> r2 = {0.5, 1.0, 1.5, 2.0, 2.5}, m2 = {0.1, 0.3, 0.6};
  analyses::StabilityChartSettings two = s;
  two.threads = 2;
  const auto g1 = analyses::upright_stability_grid(omega, alpha, r2, m2, s);
  const auto g2 = analyses::upright_stability_grid(omega, alpha, r2, m2, two);
  EXPECT_EQ(g1.growth_rate, g2.growth_rate);
}

// Averaged against exact steady amplitudes as the resonance approaches the threshold of the
// undamped system (M -> 0 at nu = 1): scale alpha = eps omega / 4 and M = 2 M_c = 8 alpha / omega
// = 2 eps with hardening beta. Then A^2 = (2 / (3 beta)) sqrt(M^2 - (4 alpha/omega)^2)
// = (2 sqrt(3) / (3 beta)) eps -> 0, and in the rescaled variable phi / sqrt(eps) the equation is
// in standard form with small parameter eps: first-order averaging predicts a relative amplitude
// error O(eps) for the first harmonic, and for max |phi| too (the third harmonic that the cubic
// term adds is O(eps) relative).
TEST(AveragingVersusCollocation, SteadyAmplitudeErrorIsFirstOrderTowardsThreshold) {
  const double omega = 0.85, beta = 1.0;
  std::vector<double> eps = {0.08, 0.04, 0.02, 0.01};
  std::vector<double> harmonic_error, max_error;
  for (double e : eps) {
    const double alpha = e * omega / 4, M = 2 * e;
    const auto c = coefficients(omega, alpha, 0.0, M, beta);
    ship::Roll1DofAveraged averaged(c);
    Roll1Dof exact(c);
    Vec p = averaged.parameters().defaults();
    const auto states = averaged.steady_states(p);
    ASSERT_EQ(states.size(), 1u);
    const auto& st = states[0];
    ASSERT_TRUE(st.stable());
    EXPECT_NEAR(st.amplitude * st.amplitude, 2 * std::sqrt(3.0) / (3 * beta) * e, 1e-12);
    const double w = omega;  // nu = 1
    cont::PeriodicOrbit guess;
    guess.mesh = cont::CollocationMesh(30, 5);
    guess.values.resize(2, guess.mesh.points());
    guess.period = 2 * kPi / w;
    for (int k = 0; k < guess.mesh.points(); ++k) {
      const double t = guess.period * guess.mesh.time(k);
      guess.values(0, k) = st.a * std::cos(w * t) + st.b * std::sin(w * t);
      guess.values(1, k) = w * (-st.a * std::sin(w * t) + st.b * std::cos(w * t));
    }
    guess.parameters = p;
    guess.shift = Vec::Zero(2);
    const auto orbit = cont::correct_periodic_orbit(exact, guess, {}, 2);
    EXPECT_EQ(orbit.floquet.unstable, 0);
    double mx = 0;
    std::complex<double> h = 0;
    const int K = 1024;
    for (int k = 0; k < K; ++k) {
      const double tau = double(k) / K, phi = orbit(tau)[0];
      mx = std::max(mx, std::abs(phi));
      h += phi * std::exp(std::complex<double>(0, -2 * kPi * tau));
    }
    harmonic_error.push_back(std::abs(2 * std::abs(h) / K / st.amplitude - 1));
    max_error.push_back(std::abs(mx / st.amplitude - 1));
  }
  for (std::size_t i = 0; i + 1 < eps.size(); ++i) {
    const double o1 = std::log2(harmonic_error[i] / harmonic_error[i + 1]);
    const double o2 = std::log2(max_error[i] / max_error[i + 1]);
    std::printf(
        "  eps %.3f: A = %.5f rad, relative error first harmonic %.3e (order %.3f), "
        "max|phi| %.3e (order %.3f)\n",
        eps[i], std::sqrt(2 * std::sqrt(3.0) / 3 * eps[i]), harmonic_error[i], o1, max_error[i],
        o2);
    if (i >= 1) {
      EXPECT_NEAR(o1, 1.0, 0.15);
      EXPECT_NEAR(o2, 1.0, 0.15);
    }
  }
}

TEST(SteadyAmplitudeCurves, ExactCurveEndsOnTheExactTongueBoundary) {
  // Hardening, moderate damping: the averaged and exact curves each run from the left tongue
  // boundary over a fold back to the right one; where the exact curve meets the upright state,
  // the Mathieu monodromy must put the exact tongue boundary (two independent methods), and the
  // averaged curve meets the averaged boundary m^2 = alpha^2 + Delta_0^2.
  const double omega = 0.85, alpha = 0.05, M = 0.26;  // averaged fold at nu = 1.105
  const auto c = coefficients(omega, alpha, 0.0, M, 0.8);
  ship::Roll1DofAveraged averaged(c);
  Vec p = averaged.parameters().defaults();
  analyses::SteadyAmplitudeSettings s;
  s.parameter_min = 0.9;
  s.parameter_max = 1.2;
  s.min_amplitude = 3e-3;
  s.ntst = 24;
  s.max_step = 0.05;
  const auto curves = analyses::steady_amplitude_curves(c, p, Roll1Dof::kTuning, s);
  for (const auto& w : curves.warnings) ADD_FAILURE() << w;
  ASSERT_EQ(curves.averaged.size(), 1u);
  ASSERT_EQ(curves.exact.size(), 1u);
  const auto& ex = curves.exact[0];
  const auto boundary = [&](double lo, double hi) {
    const auto g = [&](double nu) {
      return analyses::tongue_function(1, nu, M, omega, alpha, 400);
    };
    double glo = g(lo);
    for (int i = 0; i < 80; ++i) {
      const double mid = 0.5 * (lo + hi), gm = g(mid);
      if ((gm > 0) == (glo > 0)) {
        lo = mid;
        glo = gm;
      } else {
        hi = mid;
      }
    }
    return 0.5 * (lo + hi);
  };
  const double left = boundary(0.9, 1.0), right = boundary(1.0, 1.2);
  EXPECT_NEAR(ex.parameter.front(), left, 1e-4);
  EXPECT_NEAR(ex.parameter.back(), right, 1e-4);
  EXPECT_LT(ex.amplitude.front(), 1.2 * s.min_amplitude);
  EXPECT_LT(ex.amplitude.back(), 1.2 * s.min_amplitude);
  int folds = 0;
  double ex_fold = 0;
  for (std::size_t i = 0; i < ex.label.size(); ++i)
    if (ex.label[i] == "LP" && ex.amplitude[i] > 0.05) {  // not the pitchforks at the ends
      ++folds;
      ex_fold = ex.parameter[i];
    }
  EXPECT_EQ(folds, 1);
  const double nu_f = omega * M / (4 * alpha);  // averaged fold (closed form)
  std::printf(
      "  exact curve %.6f .. %.6f (Floquet boundaries %.6f, %.6f); fold exact %.5f, "
      "averaged %.5f\n",
      ex.parameter.front(), ex.parameter.back(), left, right, ex_fold, nu_f);
  // First-order agreement only (eps ~ M = 0.26 here; the order is tested above).
  EXPECT_NEAR(ex_fold, nu_f, 0.25 * (nu_f - 1));
  EXPECT_GT(ex_fold, 1.0);
}

TEST(RollAmplitudeMap, GrimEffectiveWaveAndHeadingTrend) {
  EXPECT_NEAR(analyses::grim_effective_wave_ratio(1.0, 0.0), 1.0, 1e-12);
  EXPECT_NEAR(analyses::grim_effective_wave_ratio(1.0, kPi), 1.0, 1e-12);
  EXPECT_NEAR(analyses::grim_effective_wave_ratio(1.0, kPi / 3), 4 / (3 * kPi), 1e-12);
  EXPECT_NEAR(analyses::grim_effective_wave_ratio(1.0, kPi / 2), 0.0, 1e-12);
  // Continuity through the removable singularity a = pi.
  EXPECT_NEAR(analyses::grim_effective_wave_ratio(1.0, 1e-3),
              analyses::grim_effective_wave_ratio(1.0 + 1e-9, 1e-3), 1e-8);

  const ship::Ship a2 = ship::load_ship("a2-purse-seiner");
  const auto c = ship::roll_coefficients(a2);
  std::vector<double> fn, chi;
  for (int i = 0; i <= 20; ++i) fn.push_back(0.02 * i);
  for (int j = 0; j <= 18; ++j) chi.push_back(kPi * j / 18);
  const auto map = analyses::roll_amplitude_map(a2, c, 1.0, fn, chi);
  ship::Roll1DofAveraged averaged(c);
  Vec p = averaged.parameters().defaults();
  bool some_resonance = false;
  for (std::size_t i = 0; i < fn.size(); ++i)
    for (std::size_t j = 0; j < chi.size(); ++j) {
      const std::size_t k = i * chi.size() + j;
      const auto wave = ship::RegularWave::from_ratios(a2.length(), 1.0, 0.0);
      const double we =
          wave.encounter_frequency(fn[i] * std::sqrt(ship::kGravity * a2.length()), chi[j]);
      EXPECT_NEAR(map.tuning[k], std::abs(we) / (2 * c.natural_frequency), 1e-14);
      EXPECT_NEAR(map.gm_variation[k],
                  c.gm_variation * analyses::grim_effective_wave_ratio(1.0, chi[j]), 1e-14);
      p[Roll1Dof::kTuning] = map.tuning[k];
      p[Roll1Dof::kGmVariation] = map.gm_variation[k];
      double best = 0;
      for (const auto& st : averaged.steady_states(p))
        if (st.stable()) best = std::max(best, st.amplitude);
      if (map.regime[k] != 3.0) {
        EXPECT_EQ(map.amplitude[k], best);
      }
      if (map.regime[k] == 1.0) some_resonance = true;
    }
  // Head seas at low speed bring the A-2 to nu = 1 in waves of its length: resonance exists.
  EXPECT_TRUE(some_resonance);
  // At a fixed tuning the averaged amplitude grows with M: the heading with the larger effective
  // wave (closer to head or following) gives the larger amplitude.
  p[Roll1Dof::kTuning] = 1.0;
  double previous = 1e9;
  for (double h : {0.0, 0.3, 0.6, 0.9}) {
    p[Roll1Dof::kGmVariation] = c.gm_variation * analyses::grim_effective_wave_ratio(1.0, h);
    double best = 0;
    for (const auto& st : averaged.steady_states(p))
      if (st.stable()) best = std::max(best, st.amplitude);
    EXPECT_LT(best, previous);
    previous = best;
  }
}

}  // namespace
