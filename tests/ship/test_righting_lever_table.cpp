// Precomputed righting-lever tables: the C2 spline reproduces GZ at the nodes and interpolates it
// between them; exact (AutoDiff) slopes give GM in calm water and on the wave (box closed forms);
// periodicity in the heel and in the position on the wave.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "ship/hydrostatics/righting_lever_table.hpp"
#include "ship/math/periodic_spline.hpp"
// After Eigen/Core (through the headers above): the unsupported module does not include it.
#include <unsupported/Eigen/AutoDiff>

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;
using AD = Eigen::AutoDiffScalar<Eigen::VectorXd>;

TEST(PeriodicSpline, InterpolatesAndConvergesAtFourthOrder) {
  double previous = 0.0;
  for (int n : {16, 32, 64}) {
    std::vector<double> f;
    for (int i = 0; i < n; ++i)
      f.push_back(std::sin(2 * kPi * i / n) + 0.3 * std::cos(4 * kPi * i / n));
    const ship::PeriodicCubicSpline s(0.0, 1.0, f);
    EXPECT_NEAR(s(0.25), f[static_cast<std::size_t>(n / 4)], 1e-13);
    EXPECT_NEAR(s(1.25), s(0.25), 1e-13);  // periodic
    double err = 0.0;
    for (double t = 0.0; t < 1.0; t += 0.0123)
      err = std::max(err, std::abs(s(t) - std::sin(2 * kPi * t) - 0.3 * std::cos(4 * kPi * t)));
    if (previous > 0.0) {
      EXPECT_NEAR(previous / err, 16.0, 2.0) << n;
    }
    previous = err;
  }
  // AutoDiff derivative equals the analytic derivative of the spline.
  std::vector<double> f;
  for (int i = 0; i < 24; ++i) f.push_back(std::exp(std::sin(2 * kPi * i / 24)));
  const ship::PeriodicCubicSpline s(0.0, 1.0, f);
  const AD t(0.377, 1, 0);
  EXPECT_NEAR(s(t).derivatives()[0], s.derivative(0.377), 1e-12);
  // Bicubic: reproduces the nodes, periodic in both variables.
  Eigen::MatrixXd g(8, 6);
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 6; ++j)
      g(i, j) = std::sin(2 * kPi * i / 8) * std::cos(2 * kPi * j / 6) + i * 0.01 * j;
  const ship::PeriodicBicubicSpline b(-1.0, 2.0, 0.0, 3.0, g);
  EXPECT_NEAR(b(-1.0 + 2.0 * 3 / 8, 3.0 * 2 / 6), g(3, 2), 1e-13);
  EXPECT_NEAR(b(0.3, 0.7), b(2.3, 3.7), 1e-13);
}

struct Box {
  double L = 50.0, B = 10.0, D = 4.0, T = 2.5, KG = 3.0;
  ship::HullGeometry geometry = ship::HullGeometry::box(L, B, D);
  ship::HullIntegrator hull{geometry, kRho};
  ship::Loading loading() const { return {kRho * L * B * T, 0.0, KG}; }
  ship::Attitude guess() const { return ship::attitude_from_draughts(loading(), L, T, T); }
};

TEST(RightingLeverTable, CalmWaterTable) {
  const Box b;
  const ship::CalmWaterRightingLever table(b.hull, b.loading(), 144, b.guess());
  // Nodes are reproduced; between them the spline is close to the directly computed GZ.
  const std::vector<double> heels{0.05, 0.33, 0.71, 1.3, 2.2, 3.0, -0.4};
  const auto direct = ship::righting_lever_curve(b.hull, b.loading(), {}, heels, b.guess());
  double worst = 0.0;
  for (const auto& p : direct) worst = std::max(worst, std::abs(table(p.heel) - p.gz));
  std::printf(
      "[ figures ] box calm-water GZ table (2.5 deg grid): max interpolation error %.1e m\n",
      worst);
  EXPECT_LT(worst, 2e-3);  // the box's GZ has kinks (deck edge, bilge) the C2 spline rounds off
  EXPECT_NEAR(table(table.heels()[80]), table.values()[80], 1e-13);
  // The exact slope at zero heel is GM (nodes spaced 2.5 deg, GZ smooth there: O(h^4)).
  const AD zero(0.0, 1, 0);
  const double gm = b.T / 2 + b.B * b.B / (12 * b.T) - b.KG;
  EXPECT_NEAR(table(zero).derivatives()[0], gm, 1e-4);
  EXPECT_NEAR(table(2 * kPi + 0.3), table(0.3), 1e-13);
}

TEST(RightingLeverTable, WaveTableGivesGmAlongTheWave) {
  // A deep box (D = 6 m): the deck edge immerses beyond 30 deg and the bilge emerges beyond
  // 21 deg, so GZ is smooth over the nodes that shape the spline near zero heel.
  Box b;
  b.D = 6.0;
  b.geometry = ship::HullGeometry::box(b.L, b.B, b.D);
  b.hull = ship::HullIntegrator(b.geometry, kRho);
  const ship::RegularWave wave{b.L, 1.0};
  const ship::WaveRightingLeverTable table(b.hull, b.loading(), wave, 0.0, 72, 4, b.guess());
  EXPECT_EQ(table.positions().size(), 4u);
  // GM of the box on the wave with trough (xi/lambda = 0) and crest (1/2) at G, closed form
  // GM + var(zeta)/(2T) (test_hydrostatics.cpp), from the table's exact slope.
  const double a = wave.amplitude(), k = wave.wave_number(), half = 0.5 * b.L;
  const double mean = a * std::sin(k * half) / (k * half);
  const double var = a * a * (0.5 + std::sin(2 * k * half) / (4 * k * half)) - mean * mean;
  const double bm = b.B * b.B / (12 * b.T), gm0 = b.T / 2 + bm - b.KG;
  const double gm = gm0 + var / (2 * b.T);
  // The spline's slope errs by at most ~h^3 max|GZ^(4)| / 24 (h = 5 deg; de Boor 1978, ch. IV),
  // with GZ^(4) from the closed form GZ = sin(phi)(GM + var/(2T cos^2) + BM tan^2/2) near zero.
  const auto closed = [&](double phi) {
    const double t = std::tan(phi), c = std::cos(phi);
    return std::sin(phi) * (gm0 + var / (2 * b.T * c * c) + 0.5 * bm * t * t);
  };
  double d4 = 0.0;
  const double h = 5.0 * kPi / 180, e = 0.01;
  for (double phi = -4 * h; phi <= 4 * h; phi += h / 4)
    d4 = std::max(d4, std::abs(closed(phi + 2 * e) - 4 * closed(phi + e) + 6 * closed(phi) -
                               4 * closed(phi - e) + closed(phi - 2 * e)) /
                          std::pow(e, 4));
  const double bound = std::pow(h, 3) * d4 / 24;
  for (double p : {0.0, 0.5}) {
    const AD heel(0.0, 2, 0), position(p, 2, 1);
    const AD gz = table(heel, position);
    EXPECT_NEAR(gz.value(), 0.0, 1e-12);
    EXPECT_NEAR(gz.derivatives()[0], gm, bound) << p;
    EXPECT_NEAR(gz.derivatives()[1], 0.0, 1e-9) << p;  // extremum of GM along the wave
  }
  // Odd in the heel (following sea) and periodic in the position.
  EXPECT_NEAR(table(0.4, 0.3), -table(-0.4, 0.3), 1e-12);
  EXPECT_NEAR(table(0.4, 0.3), table(0.4, 1.3), 1e-12);
}

}  // namespace
