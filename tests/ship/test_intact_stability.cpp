// Intact-stability criteria and the limiting KG: the areas under GZ of a wall-sided box against
// their closed form (and the trapezoid's second-order convergence), the limiting KG of one area
// requirement against its closed form, the form factor C evaluated by hand, and ship C's
// limiting KGs checked by recomputing its GZ curve at the limit with the hull integrator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hydrostatics/intact_stability.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;
constexpr double kRho = 1025.0;

// A box wall-sided to 45 deg: the bilge emerges at atan(T / (B/2)), the deck edge immerses at
// atan((D - T) / (B/2)), both 45 deg.
struct WallSidedBox {
  double L = 60.0, B = 10.0, D = 10.0, T = 5.0, KG = 3.5;  // GM 0.667 m
  ship::HullGeometry geometry = ship::HullGeometry::box(L, B, D);
  ship::HullIntegrator hull{geometry, kRho};
  ship::Loading loading(double kg) const { return {kRho * L * B * T, 0.0, kg}; }
  ship::Attitude guess() const { return ship::attitude_from_draughts(loading(KG), L, T, T); }
  double bm() const { return B * B / (12.0 * T); }
  double gm(double kg) const { return T / 2 + bm() - kg; }
  // int_0^phi sin(a) (GM + BM tan^2(a) / 2) da = GM (1 - cos) + BM/2 (cos + sec - 2).
  double area(double kg, double phi) const {
    const double c = std::cos(phi);
    return gm(kg) * (1.0 - c) + 0.5 * bm() * (c + 1.0 / c - 2.0);
  }
  std::vector<ship::RightingLeverPoint> curve(double kg, double step_deg, double to_deg) const {
    std::vector<double> heels;
    for (int i = 0; i * step_deg <= to_deg + 1e-9; ++i) heels.push_back(i * step_deg * kDeg);
    return ship::righting_lever_curve(hull, loading(kg), {}, heels, guess());
  }
};

TEST(HydrostaticsIntactStability, WallSidedAreasConvergeToTheClosedForm) {
  const WallSidedBox b;
  double previous = 0.0;
  for (double step : {2.0, 1.0, 0.5}) {
    const auto p =
        ship::righting_lever_properties(b.curve(b.KG, step, 44.0), b.gm(b.KG), 44 * kDeg);
    const double e30 = std::abs(p.area_to_30 - b.area(b.KG, 30 * kDeg));
    const double e40 = std::abs(p.area_to_40 - b.area(b.KG, 40 * kDeg));
    std::printf(
        "[ figures ] wall-sided box, heel step %.1f deg: area 0-30 error %.2e, 0-40 "
        "error %.2e m rad (closed form %.5f, %.5f)\n",
        step, e30, e40, b.area(b.KG, 30 * kDeg), b.area(b.KG, 40 * kDeg));
    EXPECT_NEAR(p.area_30_to_40, p.area_to_40 - p.area_to_30, 1e-15);
    EXPECT_LT(e40, 3e-4);
    if (previous > 0.0) {
      // Trapezoid: halving the step cuts the error about four times.
      EXPECT_GT(previous / e40, 3.5);
      EXPECT_LT(previous / e40, 4.5);
    }
    previous = e40;
  }
}

TEST(HydrostaticsIntactStability, RequirementsReadTheCurve) {
  // A hand-made curve on a 1-deg grid, against its closed-form properties.
  std::vector<ship::RightingLeverPoint> c;
  for (int i = 0; i <= 90; ++i)
    c.push_back({i * kDeg, 0.8 * std::sin(2.0 * i * kDeg) * std::cos(i * kDeg), {}});
  const auto p = ship::righting_lever_properties(c, 1.6);
  // GZ = 0.8 sin(2 phi) cos(phi) = 1.6 sin(phi) cos^2(phi): max at tan^2 = 1/2 (35.26 deg), zero
  // at 90 deg; area int_0^x = 1.6 (1 - cos^3 x) / 3.
  EXPECT_NEAR(p.heel_of_gz_max / kDeg, 35.0, 0.5);
  EXPECT_NEAR(p.gz_max, 1.6 / std::sqrt(3.0) * 2.0 / 3.0, 1e-3);
  EXPECT_NEAR(p.vanishing_angle / kDeg, 90.0, 1e-9);
  EXPECT_NEAR(p.flooding_angle, p.vanishing_angle, 0.0);
  auto area = [](double x) { return 1.6 * (1.0 - std::pow(std::cos(x), 3)) / 3.0; };
  EXPECT_NEAR(p.area_to_30, area(30 * kDeg), 1e-4);
  EXPECT_NEAR(p.area_to_40, area(40 * kDeg), 1e-4);
  EXPECT_NEAR(p.area_to_flooding, area(90 * kDeg), 1e-4);
  EXPECT_NEAR(p.gz_beyond_30, p.gz_max, 0.0);  // the maximum lies beyond 30 deg
  const auto general = ship::general_intact_stability(p);
  ASSERT_EQ(general.size(), 6u);
  for (const auto& r : general) EXPECT_TRUE(r.met()) << r.clause;
  // A flooding angle of 35 deg cuts the 0-40 area at 35 deg.
  const auto cut = ship::righting_lever_properties(c, 1.6, 35 * kDeg);
  EXPECT_NEAR(cut.area_to_40, area(35 * kDeg), 1e-4);
  EXPECT_NEAR(cut.area_to_flooding, area(35 * kDeg), 1e-4);
  const std::vector<ship::RightingLeverPoint> not_from_zero{c[1], c[2]};
  EXPECT_THROW(ship::righting_lever_properties(not_from_zero, 1.0), cont::InputError);
}

TEST(HydrostaticsIntactStability, LimitingKgOfOneAreaRequirementIsTheClosedForm) {
  // Requirement: area 0-30 deg >= 0.055 m rad. For the wall-sided box the limit is
  // GM = (0.055 - BM/2 (cos + sec - 2)) / (1 - cos) at 30 deg.
  const WallSidedBox b;
  const double c30 = std::cos(30 * kDeg);
  const double gm_limit = (0.055 - 0.5 * b.bm() * (c30 + 1.0 / c30 - 2.0)) / (1.0 - c30);
  const double kg_exact = b.T / 2 + b.bm() - gm_limit;
  const ship::StabilityCriterion area30 = [](const ship::RightingLeverProperties& gz, double) {
    return std::vector<ship::StabilityRequirement>{{"area 0-30", gz.area_to_30, 0.055}};
  };
  const auto limit = ship::limiting_kg(b.curve(b.KG, 0.25, 44.0), b.KG, b.gm(b.KG),
                                       b.T / 2 + b.bm(), area30, 1e-9);
  std::printf(
      "[ figures ] wall-sided box, area 0-30 >= 0.055: limiting KG %.6f m, closed form "
      "%.6f m (GM %.6f)\n",
      limit.kg, kg_exact, gm_limit);
  EXPECT_NEAR(limit.kg, kg_exact, 2e-4);  // the trapezoid's error at 0.25 deg, / (1 - cos 30)
  EXPECT_EQ(limit.governing, "area 0-30");
  EXPECT_NEAR(limit.gm0, b.gm(limit.kg), 1e-9);
}

TEST(HydrostaticsIntactStability, FormFactorByHand) {
  ship::FormFactorParticulars p;
  p.draught = 9.0;
  p.depth = 16.0;
  p.breadth = 28.0;
  p.length = 160.0;
  p.block = 0.6;
  p.waterplane = 0.75;
  // (9 x 16 / 784) x 0.8 x sqrt(9 / 12) x sqrt(100 / 160) = 0.183673 x 0.8 x 0.866025 x 0.790569
  // = 0.1006022.
  EXPECT_NEAR(ship::container_form_factor(p, 12.0), 0.1006022, 1e-7);
  // KG is taken no less than d.
  EXPECT_DOUBLE_EQ(ship::container_form_factor(p, 5.0), ship::container_form_factor(p, 9.0));
  const auto r = ship::container_ship_intact_stability({}, 0.1);
  EXPECT_NEAR(r[0].minimum, 0.09, 1e-15);
  EXPECT_NEAR(r[4].minimum, 0.42, 1e-15);
}

TEST(HydrostaticsIntactStability, ShipCLimitingKgHoldsOnItsRecomputedCurve) {
  // The limit comes from the GZ curve at the ship's own KG shifted by (KG - KG_ref) sin(phi);
  // recomputing the curve with G at the limit (free trim) must give the governing requirement
  // just met and every other one met.
  const ship::Ship s = ship::load_ship("kreuzer-wendt-ship-c");
  const ship::ShipHydrostatics hs(s);
  std::vector<double> heels;
  for (int i = 0; i <= 180; ++i) heels.push_back(i * kDeg);
  for (auto criteria : {ship::StabilityCriteria::General, ship::StabilityCriteria::ContainerShip}) {
    const ship::LimitingKg limit = ship::limiting_kg(s, hs, criteria);
    ship::Loading at_limit = hs.loading();
    at_limit.kg = limit.kg;
    const ship::Attitude upright = hs.upright().attitude;
    const auto curve = ship::righting_lever_curve(hs.integrator(), at_limit, {}, heels, upright);
    const double gm = ship::metacentric_height(hs.integrator(), at_limit, {}, upright);
    const auto direct = ship::stability_criterion(s, hs, criteria)(
        ship::righting_lever_properties(curve, gm), limit.kg);
    std::printf("[ figures ] ship C, %s: limiting KG %.4f m (GM %.4f m), governed by %s\n",
                criteria == ship::StabilityCriteria::General ? "general criteria"
                                                             : "container-ship criteria",
                limit.kg, limit.gm0, limit.governing.c_str());
    ASSERT_FALSE(limit.governing.empty());
    ASSERT_EQ(direct.size(), limit.requirements.size());
    for (std::size_t i = 0; i < direct.size(); ++i) {
      const double scale = std::abs(direct[i].minimum);
      EXPECT_NEAR(direct[i].value, limit.requirements[i].value, 1e-4 * scale + 1e-6)
          << direct[i].clause;
      if (direct[i].clause == limit.governing) {
        std::printf("[ figures ]   recomputed %s: %.6f, minimum %.6f\n", direct[i].clause.c_str(),
                    direct[i].value, direct[i].minimum);
        EXPECT_NEAR(direct[i].value, direct[i].minimum, 1e-4 * scale);
      } else {
        EXPECT_GT(direct[i].value, direct[i].minimum * (1.0 - 1e-4)) << direct[i].clause;
      }
    }
    EXPECT_NEAR(limit.gm0, gm, 1e-3);
  }
}

}  // namespace
