// Offsets tables: parsing, the errors that name file, row and column, PCHIP's shape
// preservation, Lewis sections against their closed forms, and hulls read from offsets files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/hull/hull_geometry.hpp"
#include "ship/hull/lewis_section.hpp"
#include "ship/hull/offsets_table.hpp"
#include "ship/math/pchip.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

const char* kTable = R"(# a small barge-like hull
x, deck, 0.0, 1.0, 2.0, 3.0
-10.0, 3.0, 0.0, 1.0, 2.0, 2.0
0.0, 3.0, 2.0, 2.0, 2.0, 2.0

10.0, 2.0, 0.0, 0.5, 1.0,
)";

TEST(OffsetsTable, Parses) {
  const ship::OffsetsTable t = ship::parse_offsets_csv(kTable, "t.csv");
  ASSERT_EQ(t.stations.size(), 3u);
  ASSERT_EQ(t.waterlines.size(), 4u);
  EXPECT_DOUBLE_EQ(t.stations[2], 10.0);
  EXPECT_DOUBLE_EQ(t.deck[2], 2.0);
  EXPECT_DOUBLE_EQ(t.half_breadth(1, 0), 2.0);
  EXPECT_TRUE(std::isnan(t.half_breadth(2, 3)));  // above the deck, left empty
}

// The InputError of parsing `text`, with source "f.csv".
cont::InputError error_of(const std::string& text) {
  try {
    ship::parse_offsets_csv(text, "f.csv");
  } catch (const cont::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return cont::InputError("", "", "");
}

TEST(OffsetsTable, SizeIsBounded) {
  // 2001 stations: the table resolves the hull no better, only integrates slower.
  std::string text = "x, deck, 0.0, 1.0\n";
  for (int i = 0; i <= 2000; ++i) text += std::to_string(-10.0 + 0.01 * i) + ", 2.0, 0.0, 1.0\n";
  const cont::InputError e = error_of(text);
  EXPECT_EQ(e.key(), "row 2002") << e.what();
  EXPECT_NE(e.reason().find("at most 2000 stations, got 2001"), std::string::npos) << e.what();
}

TEST(OffsetsTable, ErrorsNameFileRowAndColumn) {
  struct Case {
    std::string text, key, reason_part;
  };
  const std::string h = "x, deck, 0.0, 1.0, 2.0\n";
  const std::vector<Case> cases = {
      {h + "-5, 2, 0, 1, 1\n0, 2, 1, 1\n", "row 3", "ragged"},
      {h + "-5, 2, 0, -1, 1\n0, 2, 1, 1, 1\n", "row 2, column 4", "negative half-breadth"},
      {h + "5, 2, 0, 1, 1\n0, 2, 1, 1, 1\n", "row 3, column 1", "increase strictly"},
      {"x, deck, 0.0, 2.0, 1.0\n-5, 2, 0, 1, 1\n0, 2, 1, 1, 1\n", "row 1, column 5",
       "waterline heights must increase"},
      {"x, 0.0, 1.0, 2.0\n-5, 0, 1, 1\n0, 1, 1, 1\n", "row 1, column 2", "missing deck"},
      {h + "-5, , 0, 1, 1\n0, 2, 1, 1, 1\n", "row 2, column 2", "missing deck height"},
      {h + "-5, 1.5, 0, , 1\n0, 2, 1, 1, 1\n", "row 2, column 4", "missing half-breadth"},
      {h + "-5, 2.5, 0, 1, 1\n0, 2, 1, 1, 1\n", "row 2, column 2", "not above the last"},
      {h + "-5, 2, 0, abc, 1\n0, 2, 1, 1, 1\n", "row 2, column 4", "expected a finite number"},
      {"# only comments\n", "header", "empty"},
      {h + "-5, 2, 0, 1, 1\n", "row 2", "at least two stations"},
  };
  for (const Case& c : cases) {
    const cont::InputError e = error_of(c.text);
    EXPECT_EQ(e.source(), "f.csv") << c.text;
    EXPECT_EQ(e.key(), c.key) << c.text << "\n" << e.what();
    EXPECT_NE(e.reason().find(c.reason_part), std::string::npos) << e.what();
  }
}

TEST(Pchip, ReproducesLinesAndPreservesShape) {
  const ship::Pchip line({0.0, 1.0, 3.0, 4.0}, {1.0, 3.0, 7.0, 9.0});
  for (double t = 0.0; t <= 4.0; t += 0.1) EXPECT_NEAR(line(t), 1.0 + 2.0 * t, 1e-14);
  // Monotone data with a flat part (a flat of side): the interpolant stays monotone and flat.
  const ship::Pchip side({0.0, 1.0, 2.0, 3.0, 4.0}, {0.0, 2.0, 3.0, 3.0, 3.0});
  double previous = -1.0;
  for (double t = 0.0; t <= 4.0; t += 0.01) {
    const double v = side(t);
    EXPECT_GE(v, previous - 1e-14);
    EXPECT_LE(v, 3.0 + 1e-14);
    if (t >= 2.0) {
      EXPECT_NEAR(v, 3.0, 1e-14);
    }
    previous = v;
  }
  // An extremum keeps its value: no overshoot (a spline would ring here).
  const ship::Pchip peak({0.0, 1.0, 2.0}, {0.0, 1.0, 0.0});
  for (double t = 0.0; t <= 2.0; t += 0.01) EXPECT_LE(peak(t), 1.0 + 1e-14);
}

TEST(LewisSection, AreaBreadthAndDraughtFromTheMap) {
  // The contour's polygon area converges to 2 b d sigma; the ellipse sigma = pi/4 is exact.
  for (const auto& [b, d, sigma] :
       std::vector<std::array<double, 3>>{{5.0, 4.0, 0.9}, {3.0, 6.0, 0.7}, {4.0, 4.0, kPi / 4}}) {
    const ship::LewisSection s = ship::lewis_section(b, d, sigma);
    EXPECT_FALSE(s.adjusted) << b << " " << d << " " << sigma;
    EXPECT_NEAR(s.scale * (1 + s.a1 + s.a3), b, 1e-12);
    EXPECT_NEAR(s.scale * (1 - s.a1 + s.a3), d, 1e-12);
    std::vector<double> y, z;
    s.contour(4001, y, z);
    double area = 0.0;  // starboard half: polygon of the contour and the centreline
    for (std::size_t i = 0; i + 1 < y.size(); ++i)
      area += 0.5 * (y[i] + y[i + 1]) * (z[i] - z[i + 1]);
    EXPECT_NEAR(2.0 * area, 2.0 * b * d * sigma, 1e-5 * b * d) << sigma;
  }
  // A rectangle is not a Lewis form: sigma is moved into the valid range.
  const ship::LewisSection r = ship::lewis_section(5.0, 2.0, 0.999);
  EXPECT_TRUE(r.adjusted);
  EXPECT_LT(r.area_coefficient, 0.999);
  EXPECT_TRUE(ship::lewis_form_is_valid(r.a1, r.a3));
}

TEST(HullGeometry, SectionPropertiesOfABox) {
  const ship::HullGeometry box = ship::HullGeometry::box(40.0, 8.0, 4.0);
  const ship::SectionProperties s = box.section_properties(3.0, 2.5);
  EXPECT_NEAR(s.breadth, 8.0, 1e-12);
  EXPECT_NEAR(s.area, 20.0, 1e-12);
  EXPECT_NEAR(s.centroid_h, 1.25, 1e-12);
  EXPECT_DOUBLE_EQ(box.deck_height(0.0), 4.0);
}

TEST(HullGeometry, OffsetsFileReferencedByAShipFile) {
  const auto dir = std::filesystem::temp_directory_path() / "capsize_offsets_test";
  std::filesystem::create_directories(dir);
  {
    // A box 20 m x 6 m x 3 m as offsets (stations at the ends and amidships).
    std::ofstream csv(dir / "box.csv");
    csv << "x, deck, 0.0, 1.5, 3.0\n-10, 3.0, 3, 3, 3\n0, 3.0, 3, 3, 3\n10, 3.0, 3, 3, 3\n";
    std::ofstream toml(dir / "ship.toml");
    toml << "name = \"offsets-box\"\n[particulars]\nlength_bp = 20.0\nbreadth = 6.0\n"
            "depth = 3.0\ndraught = 1.5\nkg = 1.5\n[hull]\nform = \"offsets\"\n"
            "offsets = \"box.csv\"\n[resistance]\npolynomial = [0.0, 0.0, 1000.0]\n"
            "[propeller]\ndiameter = 1.0\nkt = [0.4, -0.3, -0.1]\nthrust_deduction = 0.1\n"
            "wake_fraction = 0.1\n";
  }
  const ship::Ship s = ship::load_ship((dir / "ship.toml").string());
  EXPECT_EQ(s.hull().form(), ship::HullForm::Offsets);
  EXPECT_NEAR(s.hull().volume(), 20.0 * 6.0 * 1.5, 1e-9);
  EXPECT_NEAR(s.find_coefficient("hydrostatics.kb")->value, 0.75, 1e-12);
  EXPECT_NEAR(s.find_coefficient("hydrostatics.bm")->value, 36.0 / (12 * 1.5), 1e-12);
  EXPECT_NEAR(s.find_coefficient("hydrostatics.gm")->value, 0.75 + 2.0 - 1.5, 1e-12);
  {  // a bad cell names the CSV file, not the ship file
    std::ofstream csv(dir / "box.csv");
    csv << "x, deck, 0.0, 1.5, 3.0\n-10, 3.0, 3, 3, 3\n0, 3.0, 3, -3, 3\n10, 3.0, 3, 3, 3\n";
  }
  try {
    ship::load_ship((dir / "ship.toml").string());
    ADD_FAILURE() << "no error";
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), (dir / "box.csv").string());
    EXPECT_EQ(e.key(), "row 3, column 4");
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
