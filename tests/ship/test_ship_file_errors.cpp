// Bad ship files: every case throws cont::InputError(file, dotted key, one-line reason).
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"

namespace {

// A valid file; each test replaces one line (or appends some) to break it.
const std::string kValid = R"(name = "test-ship"
[particulars]
length_bp = 40.0
breadth = 8.0
depth = 4.0
draught = 2.0
displacement = 656000.0
[hull]
form = "box"
[resistance]
polynomial = [0.0, 0.0, 3000.0]
[propeller]
diameter = 1.5
kt = [0.4, -0.3, -0.1]
thrust_deduction = 0.2
wake_fraction = 0.25
)";

std::string replace_in(std::string text, const std::string& line, const std::string& with) {
  const auto at = text.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  if (at != std::string::npos) text.replace(at, line.size(), with);
  return text;
}

std::string replace(const std::string& line, const std::string& with) {
  std::string text = kValid;
  const auto at = text.find(line);
  EXPECT_NE(at, std::string::npos) << line;
  text.replace(at, line.size(), with);
  return text;
}

// Parses `text` as "bad.toml" and checks the error's source, key and that the reason mentions
// `says` and is one line.
void expect_error(const std::string& text, const std::string& key, const std::string& says) {
  try {
    ship::parse_ship(text, "bad.toml");
    ADD_FAILURE() << "no InputError for key " << key;
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), "bad.toml");
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(e.reason().find(says), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()), "bad.toml: " + key + ": " + e.reason());
  }
}

TEST(ShipFile, ValidBaseParses) {
  const ship::Ship s = ship::parse_ship(kValid, "good.toml");
  EXPECT_EQ(s.name(), "test-ship");
  EXPECT_EQ(s.source(), "good.toml");
  EXPECT_NEAR(s.mass(), 656000.0, 1e-9);
}

TEST(ShipFileErrors, NotToml) {
  expect_error(replace("length_bp = 40.0", "length_bp = = 40"), "line 3, column 13",
               "not valid TOML");
}
TEST(ShipFileErrors, MissingName) {
  expect_error(replace("name = \"test-ship\"", ""), "name", "missing");
}
TEST(ShipFileErrors, UnknownTopLevelKey) {
  expect_error(kValid + "[particular]\nx = 1\n", "particular", "unknown key");
}
TEST(ShipFileErrors, UnknownKeyTypo) {
  expect_error(replace("length_bp = 40.0", "length_bp = 40.0\nlenght_bp = 40.0"),
               "particulars.lenght_bp", "unknown key");
}
TEST(ShipFileErrors, MissingLength) {
  expect_error(replace("length_bp = 40.0", ""), "particulars.length_bp", "missing");
}
TEST(ShipFileErrors, WrongType) {
  expect_error(replace("length_bp = 40.0", "length_bp = \"40\""), "particulars.length_bp",
               "expected a number, got a string");
}
TEST(ShipFileErrors, NonPositiveLength) {
  expect_error(replace("length_bp = 40.0", "length_bp = 0.0"), "particulars.length_bp",
               "must lie in [1, 500] (length between perpendiculars [m]), got 0");
}
TEST(ShipFileErrors, NonPositiveMass) {
  expect_error(replace("displacement = 656000.0", "displacement = -1.0"),
               "particulars.displacement", "must lie in (0, 1e+09]");
}
TEST(ShipFileErrors, BlockCoefficientAboveOne) {
  expect_error(replace("displacement = 656000.0", "block_coefficient = 1.2"),
               "particulars.block_coefficient", "must lie in [0.1, 1]");
}
TEST(ShipFileErrors, BlockCoefficientZero) {
  expect_error(replace("displacement = 656000.0", "block_coefficient = 0"),
               "particulars.block_coefficient", "must lie in [0.1, 1]");
}
TEST(ShipFileErrors, InfiniteNumber) {
  expect_error(replace("breadth = 8.0", "breadth = inf"), "particulars.breadth", "finite");
}
TEST(ShipFileErrors, NanNumber) {
  expect_error(replace("depth = 4.0", "depth = nan"), "particulars.depth", "finite");
}
TEST(ShipFileErrors, NonFiniteArrayElement) {
  expect_error(replace("polynomial = [0.0, 0.0, 3000.0]", "polynomial = [0.0, nan, 3000.0]"),
               "resistance.polynomial", "element 1 is not a finite number");
}
TEST(ShipFileErrors, DraughtAboveDepth) {
  expect_error(replace("draught = 2.0", "draught = 4.5"), "particulars.draught",
               "exceeds the depth");
}
TEST(ShipFileErrors, NegativeDraught) {
  expect_error(replace("draught = 2.0", "draught = -2.0"), "particulars.draught",
               "must be >= 0.04 (mean draught [m], at least 0.01 depth), got -2");
}
TEST(ShipFileErrors, DraughtGivenTwice) {
  expect_error(replace("draught = 2.0", "draught = 2.0\ndraught_fore = 2.0"), "particulars.draught",
               "not both");
}
TEST(ShipFileErrors, DraughtAftMissing) {
  expect_error(replace("draught = 2.0", "draught_fore = 2.0"), "particulars.draught_aft",
               "missing");
}
TEST(ShipFileErrors, BreadthNotBelowLength) {
  expect_error(replace("breadth = 8.0", "breadth = 41.0"), "particulars.breadth",
               "must lie in [0.8, 40)");
}
TEST(ShipFileErrors, DisplacementInconsistentWithHull) {
  // rho L B d = 1025 x 40 x 8 x 2 = 656 000 kg; 5 % more is beyond the 2 % tolerance.
  expect_error(replace("displacement = 656000.0", "displacement = 688800.0"),
               "particulars.displacement", "inconsistent with the hull");
}
TEST(ShipFileErrors, BlockCoefficientInconsistentWithHull) {
  expect_error(replace("displacement = 656000.0", "block_coefficient = 0.6"),
               "particulars.block_coefficient", "inconsistent with the hull");
}
TEST(ShipFileErrors, LcgInconsistentWithHull) {
  expect_error(replace("displacement = 656000.0", "lcg = 2.0"), "particulars.lcg",
               "G lies above B");
}
TEST(ShipFileErrors, UnknownHullForm) {
  expect_error(replace("form = \"box\"", "form = \"catamaran\""), "hull.form", "expected \"box\"");
}
TEST(ShipFileErrors, KeyNotOfThisHullForm) {
  expect_error(replace("form = \"box\"", "form = \"box\"\nstations = 11"), "hull.stations",
               "form = \"box\" takes only");
}
TEST(ShipFileErrors, WigleyWithTrim) {
  std::string text =
      replace("draught = 2.0\ndisplacement = 656000.0", "draught_fore = 1.9\ndraught_aft = 2.1");
  text.replace(text.find("form = \"box\""), 12, "form = \"wigley\"");
  expect_error(text, "hull.form", "needs an even keel");
}
TEST(ShipFileErrors, HullArraysOfDifferentLengths) {
  expect_error(replace("form = \"box\"",
                       "form = \"sections\"\nx = [-20.0, 0.0, 20.0]\nbreadth = [8.0, 8.0]\ndraught "
                       "= [2.0, 2.0, 2.0]\narea = [16.0, 16.0, 16.0]"),
               "hull.breadth", "all station arrays must have the same length");
}
TEST(ShipFileErrors, HullStationsNotIncreasing) {
  expect_error(
      replace("form = \"box\"",
              "form = \"sections\"\nx = [-20.0, 5.0, 0.0, 20.0]\nbreadth = [8.0, 8.0, 8.0, "
              "8.0]\ndraught = [2.0, 2.0, 2.0, 2.0]\narea = [16.0, 16.0, 16.0, 16.0]"),
      "hull.x", "must increase strictly");
}
TEST(ShipFileErrors, SectionAreaAboveBreadthTimesDraught) {
  expect_error(replace("form = \"box\"",
                       "form = \"sections\"\nx = [-20.0, 0.0, 20.0]\nbreadth = [8.0, 8.0, "
                       "8.0]\ndraught = [2.0, 2.0, 2.0]\narea = [16.0, 17.0, 16.0]"),
               "hull.area", "exceeds breadth x draught");
}
TEST(ShipFileErrors, MissingResistance) {
  expect_error(replace("[resistance]\npolynomial = [0.0, 0.0, 3000.0]", ""), "resistance",
               "missing");
}
TEST(ShipFileErrors, NegativeResistance) {
  expect_error(replace("polynomial = [0.0, 0.0, 3000.0]", "polynomial = [0.0, 0.0, -3000.0]"),
               "resistance.polynomial", "must be positive");
}
TEST(ShipFileErrors, PolynomialAndMethod) {
  expect_error(replace("polynomial = [0.0, 0.0, 3000.0]",
                       "polynomial = [0.0, 0.0, 3000.0]\nmethod = \"holtrop-mennen\""),
               "resistance.method", "not both");
}
TEST(ShipFileErrors, HoltropOptionWithPolynomial) {
  expect_error(
      replace("polynomial = [0.0, 0.0, 3000.0]", "polynomial = [0.0, 0.0, 3000.0]\ndegree = 5"),
      "resistance.degree", "only with method");
}
TEST(ShipFileErrors, ThrustCoefficientsNotThree) {
  expect_error(replace("kt = [0.4, -0.3, -0.1]", "kt = [0.4, -0.3]"), "propeller.kt",
               "expected 3 coefficients");
}
TEST(ShipFileErrors, NoBollardThrust) {
  expect_error(replace("kt = [0.4, -0.3, -0.1]", "kt = [-0.1, -0.3, -0.1]"), "propeller.kt",
               "k0 = K_T(0) must be positive");
}
TEST(ShipFileErrors, ThrustDeductionNotBelowOne) {
  expect_error(replace("thrust_deduction = 0.2", "thrust_deduction = 1.0"),
               "propeller.thrust_deduction", "must lie in [0, 1)");
}
TEST(ShipFileErrors, TwinScrewWithoutWake) {
  expect_error(replace("wake_fraction = 0.25", "count = 2"), "propeller.wake_fraction",
               "single-screw");
}
TEST(ShipFileErrors, PropellerLargerThanDepth) {
  expect_error(replace("diameter = 1.5", "diameter = 5.0"), "propeller.diameter",
               "exceeds the depth");
}
TEST(ShipFileErrors, BSeriesOutOfRange) {
  expect_error(
      replace("kt = [0.4, -0.3, -0.1]", "pitch_ratio = 2.0\nblade_area_ratio = 0.7\nblades = 4"),
      "propeller.pitch_ratio", "must lie in [0.5, 1.4]");
}
TEST(ShipFileErrors, NegativeAddedMass) {
  expect_error(kValid + "[added_mass]\nsurge = -10.0\n", "added_mass.surge",
               "must lie in [0, 6.56e+06]");
}
TEST(ShipFileErrors, WaterDensityImplausible) {
  expect_error(kValid + "[water]\ndensity = 10.0\n", "water.density", "must lie in [900, 1100]");
}
TEST(ShipFileErrors, SourceForAValueNotGiven) {
  expect_error(kValid + "[sources]\n\"particulars.kg\" = \"somewhere\"\n", "sources.particulars.kg",
               "names no value given");
}
TEST(ShipFileErrors, ParametricHullWithoutLcb) {
  std::string text = replace("form = \"box\"", "form = \"parametric\"");
  text.replace(text.find("656000.0"), 8, "400000.0");  // C_b = 0.61
  expect_error(text, "hull.lcb", "needs hull.lcb or particulars.lcg");
}
TEST(ShipFileErrors, ParametricHullFullerThanItsMidshipSection) {
  // C_b = 1 leaves no room for C_P = C_b / C_M < 1.
  expect_error(replace("form = \"box\"", "form = \"parametric\"\nlcb = 0.0"),
               "particulars.midship_coefficient", "too small");
}
TEST(ShipFileErrors, UnknownShipName) {
  try {
    ship::load_ship("/nonexistent/ship.toml");
    ADD_FAILURE() << "no InputError";
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/ship.toml");
    EXPECT_EQ(e.key(), "ship");
    EXPECT_NE(e.reason().find("a2-purse-seiner"), std::string::npos) << e.what();
  }
}

// Absurd values of the kind a fuzzer writes: each is outside its documented range
// (SHIP_FORMAT.md) and the message quotes it as typed.
TEST(ShipFileRanges, AbsurdParticulars) {
  expect_error(replace("length_bp = 40.0", "length_bp = 1e15"), "particulars.length_bp",
               "got 1e+15");
  expect_error(replace("depth = 4.0", "depth = 2147483648"), "particulars.depth",
               "must lie in [0.4, 40]");
  expect_error(replace("draught = 2.0", "draught = 5e-324"), "particulars.draught", "got 5e-324");
  expect_error(
      replace("draught = 2.0", "draught = 2.0\nkg = 1e308"), "particulars.kg",
      "must lie in (0, 6] (height of G above the keel [m], at most 1.5 depth), got 1e+308");
  expect_error(replace("draught = 2.0", "draught = 2.0\ngm = -20"), "particulars.gm",
               "must lie in [-4, 8]");
  expect_error(replace("draught = 2.0", "draught = 2.0\nroll_period = 1e9"),
               "particulars.roll_period", "must lie in [0.3, 100]");
  expect_error(replace("breadth = 8.0", "breadth = 1e-300"), "particulars.breadth", "got 1e-300");
}
TEST(ShipFileRanges, WigleyWithAVanishingDraughtIsAnInputError) {
  // Once "internal error: Pchip: nodes must increase strictly" (exit 1).
  std::string wigley = replace("form = \"box\"", "form = \"wigley\"");
  wigley = replace_in(wigley, "displacement = 656000.0\n", "");
  expect_error(replace_in(wigley, "draught = 2.0", "draught = 5e-324"), "particulars.draught",
               "got 5e-324");
}
TEST(ShipFileRanges, KgFarAboveKm) {
  // A box 40 x 2 x 4 m at 2 m: KM = 1 + 4/24 = 1.17 m; KG 6 m (1.5 D, within its range) gives
  // GM = -4.83 m, below -B/2: no loading of a ship.
  std::string narrow = replace("breadth = 8.0", "breadth = 2.0");
  narrow = replace_in(narrow, "displacement = 656000.0", "kg = 6.0");
  expect_error(narrow, "particulars.kg", "below -B/2 = -1 m");
}
TEST(ShipFileRanges, KgAndGmThatDisagree) {
  // Box: KM = 1 + 64/24 = 3.667 m; GM 1.5 m puts the fluid KG at 2.167 m, 0.83 m below the
  // solid KG 3 m: a negative free-surface correction (once shown as kg_difference -0.83 m).
  expect_error(replace("displacement = 656000.0", "kg = 3.0\ngm = 1.5"), "particulars.gm",
               "disagree");
  // A free-surface correction of 0.17 m (fluid KG above the solid one) is a loading.
  const ship::Ship s =
      ship::parse_ship(replace("displacement = 656000.0", "kg = 2.0\ngm = 1.5"), "good.toml");
  bool found = false;
  for (const auto& c : s.coefficients())
    if (c.key == "hydrostatics.kg_difference") {
      found = true;
      EXPECT_NEAR(c.value, 3.0 + 2.0 / 3.0 - 1.5 - 2.0, 1e-6);
    }
  EXPECT_TRUE(found);
}
TEST(ShipFileRanges, ResistancePolynomialBounded) {
  std::string many = "polynomial = [0.0, 0.0, 3000.0";
  for (int i = 0; i < 10; ++i) many += ", 0.0";
  expect_error(replace("polynomial = [0.0, 0.0, 3000.0]", many + "]"), "resistance.polynomial",
               "at most 12 coefficients (degree 11), got 13");
  // Each coefficient finite, but R(u) overflows: not a resistance.
  expect_error(replace("polynomial = [0.0, 0.0, 3000.0]", "polynomial = [0.0, 0.0, 1e308, 1e308]"),
               "resistance.polynomial", "positive and finite");
}
TEST(ShipFileRanges, ThrustCoefficientsBounded) {
  expect_error(replace("kt = [0.4, -0.3, -0.1]", "kt = [0.4, -0.3, -1e300]"), "propeller.kt",
               "got -1e+300");
}
TEST(ShipFileRanges, ManoeuvringDerivativesBounded) {
  expect_error(kValid + "[manoeuvring]\nY_v = -1e200\n", "manoeuvring.Y_v",
               "must lie in [-10, 10]");
}
TEST(ShipFileRanges, EveryBuiltInShipIsFiniteAndInRange) {
  for (const auto& name : ship::builtin_ship_names()) {
    const ship::Ship s = ship::load_ship(name);
    for (const auto& c : s.coefficients())
      EXPECT_TRUE(std::isfinite(c.value)) << name << ": " << c.key;
  }
}

// Input files must be regular files of at most 16 MiB, checked before anything is read.
void expect_file_error(const std::string& path, const std::string& says) {
  try {
    ship::load_ship(path);
    ADD_FAILURE() << "no InputError for " << path;
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_EQ(e.key(), "ship");
    EXPECT_NE(e.reason().find(says), std::string::npos) << e.what();
  }
}
TEST(ShipFileInput, DevicesDirectoriesAndLargeFilesAreNotRead) {
  expect_file_error("/dev/zero", "not a regular file (a character device)");
  expect_file_error("/dev/urandom", "not a regular file (a character device)");
  const auto dir = std::filesystem::temp_directory_path() / "capsize-ship-input-test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  expect_file_error(dir.string(), "not a regular file (a directory)");
  const auto fifo = dir / "fifo.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_file_error(fifo.string(), "not a regular file (a FIFO)");
  const auto big = dir / "big.toml";
  std::ofstream(big).put('#');
  std::filesystem::resize_file(big, (16u << 20) + 1);  // sparse: nothing is written
  expect_file_error(big.string(), "exceeds the limit of 16777216 bytes");
  std::filesystem::remove_all(dir);
}
TEST(ShipFileInput, OffsetsThatAreADeviceAreNotRead) {
  std::string text = replace("form = \"box\"", "form = \"offsets\"\noffsets = \"/dev/zero\"");
  try {
    ship::parse_ship(text, "/tmp/bad.toml");
    ADD_FAILURE() << "no InputError";
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), "/dev/zero");
    EXPECT_EQ(e.key(), "offsets");
    EXPECT_NE(e.reason().find("not a regular file"), std::string::npos) << e.what();
  }
}

}  // namespace
