// Hydrostatics against closed forms: the box barge (upright values, the wall-sided GZ formula,
// an independent 2-D computation through 180 deg, the trimmed equilibrium, GM and GZ on a wave),
// the Wigley hull (volume, waterplane and centre of buoyancy converging with the stations), GZ
// symmetry, and GM as the slope of GZ.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "ship/hydrostatics/righting_lever.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRho = 1025.0;

struct Box {
  double L = 50.0, B = 10.0, D = 4.0, T = 2.5, KG = 3.0;
  ship::HullGeometry geometry = ship::HullGeometry::box(L, B, D);
  ship::HullIntegrator hull{geometry, kRho};
  ship::Loading loading() const { return {kRho * L * B * T, 0.0, KG}; }
  ship::Attitude guess() const { return ship::attitude_from_draughts(loading(), L, T, T); }
  double bm() const { return B * B / (12.0 * T); }
  double gm() const { return T / 2 + bm() - KG; }
};

TEST(Hydrostatics, BoxUpright) {
  const Box b;
  const ship::UprightHydrostatics h = ship::upright_hydrostatics(b.hull, b.L, b.T, b.T);
  EXPECT_NEAR(h.volume, b.L * b.B * b.T, 1e-9);
  EXPECT_NEAR(h.kb, b.T / 2, 1e-12);
  EXPECT_NEAR(h.lcb, 0.0, 1e-12);
  EXPECT_NEAR(h.waterplane_area, b.L * b.B, 1e-9);
  EXPECT_NEAR(h.lcf, 0.0, 1e-12);
  EXPECT_NEAR(h.bm_transverse, b.bm(), 1e-12);
  EXPECT_NEAR(h.bm_longitudinal, b.L * b.L / (12 * b.T), 1e-9);
  const double gm = ship::metacentric_height(b.hull, b.loading(), {}, b.guess());
  EXPECT_NEAR(gm, b.gm(), 1e-8);
}

TEST(Hydrostatics, BoxFollowsTheWallSidedFormula) {
  // GZ = sin(phi) (GM + BM tan^2(phi)/2) until the deck edge immerses (tan = (D-T)/(B/2)) or the
  // bilge emerges (tan = T/(B/2)), exactly for the polygon of a box.
  const Box b;
  const double limit = std::atan(std::min(b.D - b.T, b.T) / (0.5 * b.B));
  std::vector<double> heels;
  for (double deg = -16.0; deg <= 16.0; deg += 2.0) heels.push_back(deg * kPi / 180);
  ASSERT_LT(16.0 * kPi / 180, limit);
  const auto gz = ship::righting_lever_curve(b.hull, b.loading(), {}, heels, b.guess());
  double worst = 0.0;
  for (const auto& p : gz) {
    const double t = std::tan(p.heel);
    const double expected = std::sin(p.heel) * (b.gm() + 0.5 * b.bm() * t * t);
    worst = std::max(worst, std::abs(p.gz - expected));
    EXPECT_NEAR(p.attitude.trim, 0.0, 1e-12);
  }
  std::printf("[ figures ] box GZ vs wall-sided formula, |phi| <= 16 deg: max error %.2e m\n",
              worst);
  EXPECT_LT(worst, 1e-10);
}

// Independent 2-D oracle for the box at any heel: the rectangle [-B/2, B/2] x [0, D] (y, h)
// rotated by phi about G, cut by a horizontal line found by bisection on the wet area, its
// centroid by direct clipping of the rectangle in the earth frame.
double box_gz_2d(const Box& b, double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  // corners in earth coordinates (Y right = starboard, Zd down) about G
  const double yc[4] = {-0.5 * b.B, 0.5 * b.B, 0.5 * b.B, -0.5 * b.B};
  const double hc[4] = {0.0, 0.0, b.D, b.D};
  double ey[4], ez[4];
  for (int i = 0; i < 4; ++i) {
    const double zb = b.KG - hc[i];
    ey[i] = c * yc[i] - s * zb;
    ez[i] = s * yc[i] + c * zb;
  }
  const auto wet = [&](double level, double& area, double& ycent) {
    // Clip the polygon to Zd > level (below the water line Zd = level), shoelace.
    std::vector<std::pair<double, double>> p;
    for (int i = 0; i < 4; ++i) {
      const int j = (i + 1) % 4;
      const bool ini = ez[i] > level, inj = ez[j] > level;
      if (ini) p.push_back({ey[i], ez[i]});
      if (ini != inj) {
        const double t = (level - ez[i]) / (ez[j] - ez[i]);
        p.push_back({ey[i] + t * (ey[j] - ey[i]), level});
      }
    }
    double a = 0.0, my = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto [y0, z0] = p[i];
      const auto [y1, z1] = p[(i + 1) % p.size()];
      const double cr = y0 * z1 - y1 * z0;
      a += 0.5 * cr;
      my += (y0 + y1) * cr / 6.0;
    }
    area = std::abs(a);
    ycent = my / a;
  };
  double lo = -20.0, hi = 20.0, area = 0.0, yb = 0.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    wet(mid, area, yb);
    (area > b.B * b.T ? lo : hi) = mid;
  }
  wet(0.5 * (lo + hi), area, yb);
  return yb;
}

TEST(Hydrostatics, BoxThrough180DegreesAgainstA2dComputation) {
  const Box b;
  std::vector<double> heels;
  for (double deg = 0.0; deg <= 180.0; deg += 7.5) heels.push_back(deg * kPi / 180);
  const auto gz = ship::righting_lever_curve(b.hull, b.loading(), {}, heels, b.guess());
  double worst = 0.0;
  for (const auto& p : gz) worst = std::max(worst, std::abs(p.gz - box_gz_2d(b, p.heel)));
  std::printf("[ figures ] box GZ 0-180 deg vs independent 2-D computation: max error %.2e m\n",
              worst);
  EXPECT_LT(worst, 1e-9);
  EXPECT_NEAR(gz.back().gz, 0.0, 1e-9);  // upside down: B on the centreline again
}

TEST(Hydrostatics, TrimmedBoxEquilibrium) {
  // G forward of midship: the box trims by the head until B lies vertically below G. For a box
  // whose ends stay immersed, with t = tan(theta): x_B = -L^2 t / (12 T), h_B = (T^2 + L^2
  // t^2/12)/(2T) (body frame, keel up), and the condition is (x_G - x_B) cos = (KG - h_B) sin...
  // i.e. t = (x_G - x_B)/(KG - h_B). Solved here by bisection in t.
  const Box b;
  ship::Loading g = b.loading();
  g.lcg = 1.2;
  const auto f = [&](double t) {
    const double xb = -b.L * b.L * t / (12 * b.T);
    const double hb = (b.T * b.T + b.L * b.L * t * t / 12) / (2 * b.T);
    return t * (b.KG - hb) - (g.lcg - xb);
  };
  double lo = -0.2, hi = 0.2;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    ((f(mid) > 0.0) == (f(hi) > 0.0) ? hi : lo) = mid;
  }
  const double t = 0.5 * (lo + hi);
  const auto e = ship::floating_equilibrium(b.hull, g, 0.0, {}, b.guess());
  EXPECT_NEAR(std::tan(e.attitude.trim), t, 1e-11);
  EXPECT_LT(e.attitude.trim, 0.0);  // by the head: bow down
  const auto [aft, fore] = ship::draughts_of(g, e.attitude, b.L);
  EXPECT_NEAR(0.5 * (aft + fore), b.T, 1e-10);
  EXPECT_NEAR(aft - fore, b.L * t, 1e-9);
}

// Box on a wave with G amidships, crest or trough at G: trim stays zero and the waterline at the
// centreline of each heeled section lies (zeta - mean)/cos(phi) above the mean draught T (the
// wave elevation is vertical, the section tilted), so the sections, each wall-sided, give
//   GZ = sin(phi) (GM + var(zeta)/(2 T cos^2 phi) + BM tan^2(phi)/2),  GM_w = GM + var(zeta)/(2T),
// with var over the length of zeta = -a cos(k x) (trough) or +a cos(k x) (crest).
TEST(Hydrostatics, BoxOnAWaveClosedForm) {
  const Box b;
  const ship::RegularWave wave{1.0 * b.L, 1.0};  // lambda = L, H = 1 m (a = 0.5 m)
  const double a = wave.amplitude(), k = wave.wave_number(), half = 0.5 * b.L;
  const double mean = -a * std::sin(k * half) / (k * half);  // trough at G; crest flips sign
  const double mean_sq = a * a * (0.5 + std::sin(2 * k * half) / (4 * k * half));
  const double var = mean_sq - mean * mean;
  const double gm_wave = b.gm() + var / (2 * b.T);
  std::vector<double> heels;
  for (double deg = -10.0; deg <= 10.0; deg += 2.5) heels.push_back(deg * kPi / 180);
  for (double xi : {0.0, 0.5 * wave.length}) {  // trough, crest at G
    const ship::WaterSurface s(wave, xi, 0.0);
    const auto gz = ship::righting_lever_curve(b.hull, b.loading(), s, heels, b.guess());
    double worst = 0.0;
    for (const auto& p : gz) {
      const double t = std::tan(p.heel);
      const double c2 = std::cos(p.heel) * std::cos(p.heel);
      worst = std::max(worst, std::abs(p.gz - std::sin(p.heel) * (b.gm() + var / (2 * b.T * c2) +
                                                                  0.5 * b.bm() * t * t)));
      EXPECT_NEAR(p.attitude.trim, 0.0, 1e-10);
    }
    EXPECT_LT(worst, 2e-6) << xi;  // the curved waterline is followed to 1e-7 of the depth
    const double gm = ship::metacentric_height(b.hull, b.loading(), s, b.guess());
    EXPECT_NEAR(gm, gm_wave, 2e-6);
    std::printf(
        "[ figures ] box on a wave (lambda = L, H = 1 m), %s at G: GM %.6f m vs closed form "
        "%.6f m; GZ max error %.1e m\n",
        xi == 0.0 ? "trough" : "crest", gm, gm_wave, worst);
  }
}

// Wigley y = (B/2)(1 - xi^2)(1 - zeta^2): V = 4 L B T/9, A_W = 2 L B/3, I_T = 4 B^3 L/105,
// I_L = B L^3/30, KB = 5 T/8 (centroid 3T/8 below the waterline).
TEST(Hydrostatics, WigleyConvergesWithStations) {
  const double L = 100.0, B = 10.0, T = 6.25, D = 10.0;
  const double volume = 4 * L * B * T / 9, aw = 2 * L * B / 3, it = 4 * B * B * B * L / 105;
  const double il = B * L * L * L / 30, kb = 5 * T / 8;
  double previous = 0.0;
  for (int n : {11, 21, 41, 81}) {
    const auto g = ship::HullGeometry::wigley(L, B, T, D, n, n / 2 + 1, 4);
    const ship::HullIntegrator hull(g, kRho);
    const auto h = ship::upright_hydrostatics(hull, L, T, T);
    const double ev = std::abs(h.volume / volume - 1);
    std::printf(
        "[ figures ] Wigley %2d stations x %2d waterlines: volume error %.2e, A_W %.2e, "
        "I_T %.2e, KB %.2e, BM_L %.2e (relative)\n",
        n, n / 2 + 1, ev, std::abs(h.waterplane_area / aw - 1),
        std::abs(h.bm_transverse * h.volume / it - 1), std::abs(h.kb / kb - 1),
        std::abs(h.bm_longitudinal * h.volume / il - 1));
    // Second order: the sections are polygons through PCHIP-refined offsets (the trapezoidal
    // error of the contour spacing, here T / (4 (waterlines - 1))).
    if (previous > 0.0) {
      EXPECT_NEAR(previous / ev, 4.0, 0.3) << n;
    }
    previous = ev;
    EXPECT_NEAR(h.lcb, 0.0, 1e-10);
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(Hydrostatics, GzIsOddInTheHeelForSymmetricConditions) {
  const double L = 100.0, B = 10.0, T = 6.25, D = 9.0;
  const auto g = ship::HullGeometry::wigley(L, B, T, D, 21, 11, 2);
  const ship::HullIntegrator hull(g, kRho);
  const ship::Loading load{kRho * 4 * L * B * T / 9, -0.5, 5.0};
  const ship::Attitude guess = ship::attitude_from_draughts(load, L, T, T);
  std::vector<double> heels;
  for (double deg = 10.0; deg <= 170.0; deg += 20.0) {
    heels.push_back(deg * kPi / 180);
    heels.push_back(-deg * kPi / 180);
  }
  const ship::RegularWave wave{L, L / 20};
  for (const ship::WaterSurface& s :
       {ship::WaterSurface(), ship::WaterSurface(wave, 0.3 * L, 0.0)}) {
    const auto gz = ship::righting_lever_curve(hull, load, s, heels, guess);
    for (std::size_t i = 0; i < gz.size(); i += 2) {
      EXPECT_NEAR(gz[i].gz, -gz[i + 1].gz, 1e-10) << gz[i].heel;
      EXPECT_NEAR(gz[i].attitude.trim, gz[i + 1].attitude.trim, 1e-10);
    }
  }
}

TEST(Hydrostatics, MetacentricHeightIsTheSlopeOfGz) {
  // KM - KG of the upright hydrostatics equals dGZ/dphi at zero heel (even keel, Wigley).
  const double L = 100.0, B = 10.0, T = 6.25, D = 9.0;
  const auto g = ship::HullGeometry::wigley(L, B, T, D, 21, 11, 2);
  const ship::HullIntegrator hull(g, kRho);
  const auto h = ship::upright_hydrostatics(hull, L, T, T);
  const ship::Loading load{kRho * h.volume, 0.0, 4.0};
  const double gm =
      ship::metacentric_height(hull, load, {}, ship::attitude_from_draughts(load, L, T, T));
  EXPECT_NEAR(gm, h.km_transverse - load.kg, 1e-7);
}

}  // namespace
