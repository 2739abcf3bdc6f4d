// Waves: the dispersion relation in deep and finite depth, Airy kinematics against the field
// equations, spectra against their closed-form moments (m0 = Hs^2/16, period ratios, ITTC
// constants, the DNV JONSWAP normalisation), irregular realisations (reproducible, sample
// statistics converging to the spectrum), and the scatter-table reader.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "cont/core/errors.hpp"
#include "ship/waves/dispersion.hpp"
#include "ship/waves/irregular_wave.hpp"
#include "ship/waves/regular_wave.hpp"
#include "ship/waves/scatter_table.hpp"
#include "ship/waves/wave_spectrum.hpp"

namespace {

using ship::kGravity;
using ship::kPi;

TEST(Dispersion, DeepFiniteAndShallow) {
  EXPECT_DOUBLE_EQ(ship::dispersion_wave_number(0.8), 0.64 / kGravity);
  for (double h : {1.0, 10.0, 50.0}) {
    for (double omega : {0.05, 0.3, 1.0, 3.0}) {
      const double k = ship::dispersion_wave_number(omega, h);
      EXPECT_NEAR(kGravity * k * std::tanh(k * h), omega * omega, 1e-14 * omega * omega);
      EXPECT_NEAR(ship::dispersion_frequency(k, h), omega, 1e-14 * omega);
    }
  }
  // Shallow water: c^2 = g h (1 - (kh)^2/3 + ...); group velocity -> c.
  const double h = 2.0, k = 0.005 / h;
  const double c = ship::dispersion_frequency(k, h) / k;
  EXPECT_NEAR(c * c / (kGravity * h), 1.0 - std::pow(k * h, 2) / 3, 1e-9);
  EXPECT_NEAR(ship::group_velocity(k, h) / c, 1.0, 1e-4);
  // Group velocity is d omega/dk (central differences) at finite depth, c/2 in deep water.
  const double k1 = 0.3, e = 1e-6;
  EXPECT_NEAR(
      ship::group_velocity(k1, 5.0),
      (ship::dispersion_frequency(k1 + e, 5.0) - ship::dispersion_frequency(k1 - e, 5.0)) / (2 * e),
      1e-8);
  EXPECT_NEAR(ship::group_velocity(k1), 0.5 * ship::dispersion_frequency(k1) / k1, 1e-15);
}

TEST(RegularWave, AiryKinematicsSatisfyTheFieldEquations) {
  // Continuity u_xi + w_z = 0 and irrotationality u_z - w_xi = 0 (z and w down: both signs flip
  // in the curl), the kinematic surface condition w(xi, 0) = c zeta'(xi), and linear Euler
  // c u_xi = p_xi / rho (in the earth frame d/dt = -c d/dxi).
  for (const ship::RegularWave wave :
       {ship::RegularWave{80.0, 2.0}, ship::RegularWave{80.0, 2.0, 12.0}}) {
    const double c = wave.celerity(), rho = 1025.0, e = 1e-5;
    for (double xi : {3.0, 17.0, 41.0}) {
      for (double z : {0.0, 2.0, 7.0}) {
        double u, w, up, wp, um, wm;
        wave.velocity(xi, z, u, w);
        wave.velocity(xi + e, z, up, wp);
        wave.velocity(xi - e, z, um, wm);
        const double u_xi = (up - um) / (2 * e), w_xi = (wp - wm) / (2 * e);
        double uz1, wz1, uz0, wz0;
        wave.velocity(xi, z + e, uz1, wz1);
        wave.velocity(xi, z - e, uz0, wz0);
        const double u_z = (uz1 - uz0) / (2 * e), w_z = (wz1 - wz0) / (2 * e);
        const double scale = wave.amplitude() * wave.frequency() * wave.wave_number();
        EXPECT_NEAR(u_xi + w_z, 0.0, 1e-6 * scale);
        EXPECT_NEAR(u_z - w_xi, 0.0, 1e-6 * scale);
        const double p_xi =
            (wave.dynamic_pressure(xi + e, z, rho) - wave.dynamic_pressure(xi - e, z, rho)) /
            (2 * e);
        EXPECT_NEAR(c * u_xi, p_xi / rho, 1e-6 * scale * c);
      }
      double u0, w0;
      wave.velocity(xi, 0.0, u0, w0);
      const double slope = (wave.elevation(xi + e) - wave.elevation(xi - e)) / (2 * e);
      EXPECT_NEAR(w0, c * slope, 1e-6 * wave.amplitude() * wave.frequency());
    }
    EXPECT_NEAR(wave.dynamic_pressure(10.0, 0.0, rho), rho * kGravity * wave.elevation(10.0), 1e-9);
  }
}

TEST(RegularWave, EncounterFrequencyAndFrequencyConstructor) {
  for (const double h : {ship::kDeepWater, 8.0}) {
    const ship::RegularWave wave = ship::RegularWave::from_frequency(0.6, 2.0, h);
    EXPECT_NEAR(wave.frequency(), 0.6, 1e-14);
    const double k = wave.wave_number(), c = wave.celerity();
    EXPECT_NEAR(c, 0.6 / k, 1e-14);
    // A ship at the celerity in a following sea rides the wave: omega_e = 0.
    EXPECT_NEAR(wave.encounter_frequency(c, 0.0), 0.0, 1e-14);
    // Head sea (chi = pi): omega + k U; beam sea: omega. The encounter period is the time
    // between crests passing the ship: lambda / (c - U cos chi).
    const double u = 7.0;
    EXPECT_NEAR(wave.encounter_frequency(u, kPi), 0.6 + k * u, 1e-14);
    EXPECT_NEAR(wave.encounter_frequency(u, 0.5 * kPi), 0.6, 1e-14);
    for (double chi : {0.0, 0.4, 2.0})
      EXPECT_NEAR(2 * kPi / std::abs(wave.encounter_frequency(u, chi)),
                  wave.length / std::abs(c - u * std::cos(chi)), 1e-10);
    // Overtaking (U cos chi > c): negative encounter frequency.
    EXPECT_LT(wave.encounter_frequency(1.5 * c, 0.0), 0.0);
  }
  // Deep-water textbook value: lambda = g T^2 / (2 pi) = 156.13 m for T = 10 s.
  const auto t10 = ship::RegularWave::from_frequency(2 * kPi / 10.0, 1.0);
  EXPECT_NEAR(t10.length, kGravity * 100.0 / (2 * kPi), 1e-10);
  EXPECT_TRUE(t10.deep());
}

TEST(WaveSpectrum, ClosedFormMomentsAndPeriods) {
  const double hs = 4.0;
  const auto pm = ship::WaveSpectrum::pierson_moskowitz(hs);
  const auto br = ship::WaveSpectrum::bretschneider(hs, 9.0);
  for (const auto* s : {&pm, &br}) {
    EXPECT_NEAR(s->moment(0), hs * hs / 16, 1e-12);
    for (int n = -1; n <= 3; ++n)
      EXPECT_NEAR(s->moment_by_quadrature(n) / s->moment(n), 1.0, 1e-10) << s->name() << " " << n;
  }
  EXPECT_NEAR(br.mean_period(), 9.0, 1e-12);
  // T_1/T_z = pi^(1/4)/Gamma(3/4) = 1.0864 (ship-stability-anchors 1.2: T01 = 1.086 Tz).
  EXPECT_NEAR(br.mean_period() / br.zero_crossing_period(), std::pow(kPi, 0.25) / std::tgamma(0.75),
              1e-12);
  EXPECT_NEAR(br.mean_period() / br.zero_crossing_period(), 1.0864, 5e-5);
  const auto bz = ship::WaveSpectrum::bretschneider_zero_crossing(hs, 8.0);
  EXPECT_NEAR(bz.zero_crossing_period(), 8.0, 1e-12);
  // ITTC 1978: S = 173 Hs^2/T1^5 ... in the form A omega^-5 exp(-B omega^-4), A = 173 Hs^2/T1^4,
  // B = 691/T1^4: the exact constants rounded.
  const double t1 = 9.0, w = 0.7;
  const double ittc = 173.0 * hs * hs / std::pow(t1, 4) / std::pow(w, 5) *
                      std::exp(-691.0 / (std::pow(t1, 4) * std::pow(w, 4)));
  EXPECT_NEAR(br(w) / ittc, 1.0, 3e-3);
  // Pierson-Moskowitz: omega_p = 0.401 sqrt(g/Hs); from the wind, Hs = 0.209 U^2/g.
  EXPECT_NEAR(pm.peak_frequency() / std::sqrt(kGravity / hs), 0.4013, 5e-4);
  const auto pw = ship::WaveSpectrum::pierson_moskowitz_wind(15.0);
  EXPECT_NEAR(pw.significant_height() / (15.0 * 15.0 / kGravity), 2 * std::sqrt(8.1e-3 / 0.74),
              1e-12);
  EXPECT_NEAR(pw.significant_height() / (15.0 * 15.0 / kGravity), 0.21, 0.002);
}

TEST(WaveSpectrum, Jonswap) {
  const double hs = 3.0, tp = 10.0;
  // gamma = 1 is the Bretschneider spectrum of the same Hs and peak period, whose mean period is
  // T_1 = (4/5)^{1/4} T_p / Gamma(3/4) (omega_p = (4B/5)^{1/4}).
  const auto j1 = ship::WaveSpectrum::jonswap(hs, tp, 1.0);
  const auto b =
      ship::WaveSpectrum::bretschneider(hs, std::pow(0.8, 0.25) * tp / std::tgamma(0.75));
  EXPECT_NEAR(j1.normalisation(), 1.0, 1e-10);
  EXPECT_NEAR(b.peak_period(), tp, 1e-12);
  for (double w : {0.3, 0.6, 0.9, 1.5}) EXPECT_NEAR(j1(w), b(w), 1e-10 * b(2 * kPi / tp));
  for (double gamma : {2.0, 3.3, 5.0}) {
    const auto j = ship::WaveSpectrum::jonswap(hs, tp, gamma);
    EXPECT_NEAR(j.moment(0), hs * hs / 16, 1e-12);
    EXPECT_NEAR(j.normalisation() / (1 - 0.287 * std::log(gamma)), 1.0, 0.01) << gamma;
    EXPECT_GT(j(2 * kPi / tp), ship::WaveSpectrum::jonswap(hs, tp, 1.0)(2 * kPi / tp));
  }
}

TEST(IrregularWave, ReproducibleAndTheVarianceOfTheComponents) {
  const auto s = ship::WaveSpectrum::jonswap(4.0, 10.0);
  ship::IrregularWaveOptions o;
  o.components = 100;
  o.seed = 42;
  const ship::LongCrestedSea a(s, o), b(s, o);
  EXPECT_EQ(a.elevation(12.0, 345.6), b.elevation(12.0, 345.6));
  o.seed = 43;
  const ship::LongCrestedSea c(s, o);
  EXPECT_NE(a.elevation(12.0, 345.6), c.elevation(12.0, 345.6));
  // Equal energy: the variance is the spectrum's m0 within the range, (1 - truncated) m0.
  EXPECT_NEAR(a.variance() / s.moment(0), 1.0 - o.truncated_energy, 1e-6);
  // The smallest cut allowed still lies inside the tabulated energy (the tail beyond it is
  // 5e-7 m0).
  o.truncated_energy = 1e-5;
  const ship::LongCrestedSea fine(s, o);
  EXPECT_NEAR(fine.variance() / s.moment(0), 1.0 - 1e-5, 1e-7);
  EXPECT_LT(fine.min_frequency(), a.min_frequency());
  EXPECT_GT(fine.max_frequency(), a.max_frequency());
  o.truncated_energy = 1e-3;
  o.spacing = ship::FrequencySpacing::Random;
  o.components = 400;
  const ship::LongCrestedSea r(s, o);
  EXPECT_NEAR(r.variance() / s.moment(0), 1.0 - o.truncated_energy, 0.03);
  // Finite depth: each component obeys its dispersion relation.
  o.depth = 15.0;
  const ship::LongCrestedSea d(s, o);
  for (const auto& k : d.components())
    EXPECT_NEAR(kGravity * k.wave_number * std::tanh(k.wave_number * 15.0),
                k.frequency * k.frequency, 1e-12);
}

// Sample variance of zeta and of d zeta/dt over records of length T, averaged over seeds, against
// m0 and m2 of the realisation: for a Gaussian sea the variance of the sample variance is about
// (2 pi / T) int S^2 d omega (one-sided S), so the error falls like T^-1/2; zero crossings give
// T_z.
TEST(IrregularWave, SampleStatisticsConvergeToTheSpectrum) {
  const auto s = ship::WaveSpectrum::bretschneider(3.0, 8.0);
  double int_s2 = 0.0, int_w4s2 = 0.0;
  for (double w = 0.01; w < 8.0; w += 0.001) {
    int_s2 += s(w) * s(w) * 0.001;
    int_w4s2 += std::pow(w, 4) * s(w) * s(w) * 0.001;
  }
  const int seeds = 2;
  for (double periods : {50.0, 200.0}) {
    const double record = periods * s.peak_period(), dt = s.peak_period() / 20;
    double m0_err = 0.0, m2_err = 0.0, tz_err = 0.0;
    for (int seed = 1; seed <= seeds; ++seed) {
      ship::IrregularWaveOptions o;
      o.components = 60;
      o.seed = static_cast<std::uint64_t>(seed);
      const ship::LongCrestedSea sea(s, o);
      double v = 0.0, vr = 0.0;
      int n = 0, crossings = 0;
      double last = sea.elevation(0.0, 0.0);
      for (double t = 0.0; t < record; t += dt, ++n) {
        const double z = sea.elevation(0.0, t), zr = sea.elevation_rate(0.0, t);
        v += z * z;
        vr += zr * zr;
        if (last < 0.0 && z >= 0.0) ++crossings;
        last = z;
      }
      v /= n;
      vr /= n;
      m0_err += (v / sea.variance() - 1.0) / seeds;
      m2_err += (vr / sea.rate_variance() - 1.0) / seeds;
      const double tz = record / crossings;
      tz_err += (tz / (2 * kPi * std::sqrt(sea.variance() / sea.rate_variance())) - 1.0) / seeds;
    }
    const double sigma = std::sqrt(2 * kPi / record * int_s2 / seeds) / s.moment(0);
    const double sigma2 = std::sqrt(2 * kPi / record * int_w4s2 / seeds) / s.moment(2);
    std::printf(
        "[ figures ] irregular sea, %d seeds x %.0f peak periods: m0 %+.4f, m2 %+.4f, Tz %+.4f "
        "(relative; expected spread of m0 %.4f, m2 %.4f)\n",
        seeds, periods, m0_err, m2_err, tz_err, sigma, sigma2);
    EXPECT_LT(std::abs(m0_err), 4 * sigma);
    EXPECT_LT(std::abs(m2_err), 4 * sigma2);
    // T_z ~ sqrt(m0/m2); counting crossings on samples dt = T_p/20 apart misses a few (< 2 %).
    EXPECT_LT(std::abs(tz_err), 2 * (sigma + sigma2) + 0.02);
  }
}

TEST(ScatterTable, ParsesAndNormalises) {
  const auto t = ship::parse_scatter_table_csv(
      "# test\nhs/tz, 5.5, 6.5, 7.5\n0.5, 10, 20, 0\n1.5, 5, 40, 25\n", "sc.csv");
  ASSERT_EQ(t.significant_heights.size(), 2u);
  ASSERT_EQ(t.zero_crossing_periods.size(), 3u);
  EXPECT_DOUBLE_EQ(t.total(), 100.0);
  EXPECT_NEAR(t.probabilities().sum(), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(t.probabilities()(1, 1), 0.4);
  struct Case {
    std::string text, key;
  };
  std::vector<Case> bad = {
      {"h, 5.5, 6.5\n0.5, 1, 2, 3\n", "row 2"},
      {"h, 5.5, 6.5\n0.5, 1, -2\n", "row 2, column 3"},
      {"h, 6.5, 5.5\n0.5, 1, 2\n", "row 1, column 3"},
      {"h, 5.5, 6.5\n1.5, 1, 2\n0.5, 1, 2\n", "row 3, column 1"},
      {"h, 5.5, 6.5\n0.5, x, 2\n", "row 2, column 2"},
      {"h, 5.5\n", "header"},
  };
  // At most 100 x 100 classes: each cell is a sea state to analyse.
  std::string wide = "h";
  for (int j = 1; j <= 101; ++j) wide += ", " + std::to_string(j);
  std::string tall = "h, 5.5\n";
  for (int i = 1; i <= 101; ++i) tall += std::to_string(0.1 * i) + ", 1\n";
  bad.push_back({wide + "\n0.5, 1\n", "row 1, column 102"});
  bad.push_back({tall, "row 102"});
  for (const Case& c : bad) {
    try {
      ship::parse_scatter_table_csv(c.text, "sc.csv");
      ADD_FAILURE() << c.text;
    } catch (const cont::InputError& e) {
      EXPECT_EQ(e.key(), c.key) << e.what();
      EXPECT_EQ(e.source(), "sc.csv");
    }
  }
}

}  // namespace
