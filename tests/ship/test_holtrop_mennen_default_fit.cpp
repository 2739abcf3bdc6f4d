// The default Holtrop-Mennen resistance of a ship file (method = "holtrop-mennen" without degree
// or max_froude_number) on generated hulls of the four usual kinds: every one is accepted without
// a warning, its fit range is Holtrop & Mennen's for its C_P, its degree is the lowest that fits
// within 5 %, and the polynomial stays within 5 % of Holtrop-Mennen evaluated directly halfway
// between the fit's sample speeds.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "ship/definition/ship_file.hpp"
#include "ship/forces/holtrop_mennen.hpp"
#include "ship/forces/resistance.hpp"
#include "ship/waves/regular_wave.hpp"

namespace {

constexpr double kRho = 1025.0;
constexpr double kTolerance = 0.05;  // the documented default's promise (SHIP_FORMAT.md)
constexpr int kSamples = 400;        // fit_resistance_polynomial's default

// Ranges of plausible hulls (design practice: Schneekluth & Bertram 1998; Holtrop & Mennen 1982
// table 1): length, C_b, L/B, B/T, C_M, lcb [% L from midship, + forward].
struct Kind {
  const char* name;
  double length[2], block[2], length_breadth[2], breadth_draught[2], midship[2], lcb[2];
};
const Kind kKinds[] = {
    {"fishing", {20, 60}, {0.45, 0.60}, {3.5, 5.0}, {2.0, 2.8}, {0.80, 0.92}, {-3.0, 0.0}},
    {"cargo", {80, 200}, {0.65, 0.80}, {5.5, 7.0}, {2.3, 3.0}, {0.97, 0.99}, {-1.0, 2.0}},
    {"container", {150, 350}, {0.55, 0.70}, {6.5, 8.5}, {2.6, 3.5}, {0.96, 0.98}, {-2.5, -0.5}},
    {"tanker", {150, 330}, {0.78, 0.86}, {5.2, 6.5}, {2.5, 3.1}, {0.99, 0.995}, {2.0, 3.5}},
};
constexpr int kHullsPerKind = 6;

struct Hull {
  std::string name;
  double length, breadth, draught, block, midship, lcb_percent;
};

// Deterministic spread over each range: the fractional parts of multiples of the golden ratio,
// a different multiple for each parameter so that they do not move together.
double spread(int hull, int parameter) {
  const double step = 0.6180339887498949 * (parameter + 1) + 0.1 * parameter;
  return std::fmod(0.5 + (hull + 1) * step, 1.0);
}

std::vector<Hull> generated_hulls() {
  std::vector<Hull> hulls;
  for (const Kind& k : kKinds)
    for (int i = 0; i < kHullsPerKind; ++i) {
      const auto at = [&](const double(&range)[2], int parameter) {
        return range[0] + (range[1] - range[0]) * spread(i, parameter);
      };
      Hull h;
      h.name = std::string(k.name) + "-" + std::to_string(i);
      h.length = at(k.length, 0);
      h.block = at(k.block, 1);
      h.breadth = h.length / at(k.length_breadth, 2);
      h.draught = h.breadth / at(k.breadth_draught, 3);
      h.midship = at(k.midship, 4);
      h.lcb_percent = at(k.lcb, 5);
      hulls.push_back(h);
    }
  return hulls;
}

std::string ship_file(const Hull& h) {
  const auto line = [](const char* key, double value) {
    return std::string(key) + " = " + std::to_string(value) + "\n";
  };
  return "name = \"" + h.name + "\"\n[particulars]\n" + line("length_bp", h.length) +
         line("breadth", h.breadth) + line("depth", 1.6 * h.draught) + line("draught", h.draught) +
         line("displacement", kRho * h.block * h.length * h.breadth * h.draught) +
         line("lcg", h.lcb_percent / 100.0 * h.length) + line("gm", 0.06 * h.breadth) +
         line("midship_coefficient", h.midship) +
         "[hull]\nform = \"parametric\"\n"
         "[resistance]\nmethod = \"holtrop-mennen\"\n"
         "[propeller]\n" +
         line("diameter", 0.7 * h.draught) +
         "pitch_ratio = 0.9\nblade_area_ratio = 0.6\nblades = 4\n";
}

double value(const ship::Ship& s, const std::string& key) {
  const ship::Coefficient* c = s.find_coefficient(key);
  if (!c) ADD_FAILURE() << s.name() << ": no " << key;
  return c ? c->value : std::nan("");
}

class HoltropMennenDefaultFit : public ::testing::TestWithParam<Hull> {};

TEST_P(HoltropMennenDefaultFit, AcceptedWithinFivePercentBetweenTheFitNodes) {
  const Hull& hull = GetParam();
  const ship::Ship s = ship::parse_ship(ship_file(hull), "generated:" + hull.name);
  EXPECT_TRUE(s.warnings().empty()) << s.warnings().front();

  // Holtrop-Mennen of the same hull, built here from the particulars the file gives and the
  // coefficients the reader derived for the parametric hull.
  ship::HoltropMennenHull h;
  h.length = s.length();
  h.breadth = s.breadth();
  h.draught_fore = h.draught_aft = s.draught();
  h.volume = s.displacement_volume();
  h.midship_coefficient = value(s, "particulars.midship_coefficient");
  h.waterplane_coefficient = value(s, "particulars.waterplane_coefficient");
  h.lcb_percent = 100.0 * value(s, "particulars.lcb") / s.length();
  const ship::HoltropMennen holtrop(h, kRho, s.kinematic_viscosity());
  const auto curve = [&](double u) { return holtrop.resistance(u).total; };

  const double prismatic = holtrop.coefficients().prismatic;
  const double fn_max = value(s, "resistance.max_froude_number");
  EXPECT_DOUBLE_EQ(fn_max, ship::holtrop_mennen_fit_froude_number(prismatic));
  const double sqrt_gl = std::sqrt(ship::kGravity * s.length());
  const double u_min = 0.1 * sqrt_gl, u_max = fn_max * sqrt_gl;

  const int degree = static_cast<int>(value(s, "resistance.degree"));
  EXPECT_EQ(s.resistance().degree(), degree);
  EXPECT_LT(value(s, "resistance.fit_max_relative_error"), kTolerance);
  double worst = 0.0;
  for (int i = 0; i + 1 < kSamples; ++i) {
    const double u = u_max * (i + 1.5) / kSamples;  // halfway between two sample speeds
    if (u < u_min) continue;
    worst = std::max(worst, std::abs(s.resistance()(u) / curve(u) - 1.0));
  }
  std::cout << hull.name << ": C_P " << prismatic << ", Fn <= " << fn_max << ", degree " << degree
            << ", error " << 100.0 * value(s, "resistance.fit_max_relative_error")
            << " % at the nodes, " << 100.0 * worst << " % between them\n";
  EXPECT_LT(worst, kTolerance) << hull.name << ": C_P " << prismatic << ", Fn <= " << fn_max
                               << ", degree " << degree;
  // Lowest degree: every lower one misses the tolerance or is not positive and increasing.
  for (int lower = 3; lower < degree; ++lower) {
    const ship::ResistanceFit f = ship::fit_resistance_polynomial(curve, u_min, u_max, lower);
    EXPECT_TRUE(f.max_relative_error > kTolerance ||
                !ship::positive_and_increasing(f.polynomial, u_max))
        << hull.name << ": degree " << lower << " would do";
  }
}

INSTANTIATE_TEST_SUITE_P(GeneratedHulls, HoltropMennenDefaultFit,
                         ::testing::ValuesIn(generated_hulls()),
                         [](const ::testing::TestParamInfo<Hull>& p) {
                           std::string n = p.param.name;
                           for (char& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

TEST(HoltropMennenDefaultFit, RangeFollowsTheTableOfHoltropAndMennen) {
  EXPECT_DOUBLE_EQ(ship::holtrop_mennen_max_froude_number(0.60), 0.45);
  EXPECT_DOUBLE_EQ(ship::holtrop_mennen_max_froude_number(0.75), 0.30);
  EXPECT_DOUBLE_EQ(ship::holtrop_mennen_max_froude_number(0.90), 0.24);
  EXPECT_NEAR(ship::holtrop_mennen_max_froude_number(0.71), 0.375, 1e-12);
  EXPECT_NEAR(ship::holtrop_mennen_max_froude_number(0.80), 0.27, 1e-12);
  // The fit ends where Holtrop's R_W-A formula gives way to the interpolation.
  EXPECT_DOUBLE_EQ(ship::holtrop_mennen_fit_froude_number(0.60), 0.40);
  EXPECT_DOUBLE_EQ(ship::holtrop_mennen_fit_froude_number(0.75), 0.30);
}

}  // namespace
