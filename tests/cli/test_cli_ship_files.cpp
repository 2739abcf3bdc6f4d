// Malformed and unphysical ship files through the real program: `ship check` and an analysis
// (`surf-riding ... --out`) must both exit 2 with one line naming the file, the key and the
// reason, and leave nothing but the ship file in the directory.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

// The example of libship/SHIP_FORMAT.md: a valid ship that every case below breaks once.
const std::string kValid = R"(name = "my-ship"
[particulars]
length_bp = 50.0
breadth = 10.0
depth = 4.0
draught = 2.5
[hull]
form = "box"
[resistance]
polynomial = [0.0, 0.0, 2500.0, 0.0, 12.0]
[propeller]
diameter = 2.0
count = 2
kt = [0.45, -0.35, -0.15]
thrust_deduction = 0.15
wake_fraction = 0.10
)";

const std::string kSections = R"(name = "sections-ship"
[particulars]
length_bp = 50.0
breadth = 10.0
depth = 4.0
draught = 2.5
[hull]
form = "sections"
x = [-25.0, -12.5, 0.0, 12.5, 25.0]
breadth = [8.0, 10.0, 10.0, 10.0, 6.0]
draught = [2.5, 2.5, 2.5, 2.5, 2.5]
area = [15.0, 24.0, 25.0, 24.0, 10.0]
[resistance]
polynomial = [0.0, 0.0, 2500.0, 0.0, 12.0]
[propeller]
diameter = 2.0
kt = [0.45, -0.35, -0.15]
thrust_deduction = 0.15
wake_fraction = 0.10
)";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos)
    ADD_FAILURE() << "'" << from << "' not in the base ship text";
  else
    text.replace(at, from.size(), to);
  return text;
}

struct BadShip {
  std::string name;
  std::string text;
  std::vector<std::string> must_name;  // besides the file path
};

void PrintTo(const BadShip& c, std::ostream* os) {
  *os << c.name;
}

class CliBadShipFile : public ::testing::TestWithParam<BadShip> {};

TEST_P(CliBadShipFile, ShipCheckAndAnalysisFailWithOneLine) {
  const BadShip& c = GetParam();
  cli_test::TempDir dir("ship");
  const std::string file = dir.write("bad.toml", c.text).string();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"ship", "check", file},
           {"surf-riding", file, "--lambda-over-l", "1.5", "--steepness", "0.05", "--out",
            (dir / "out").string()}}) {
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("capsize: error: ", 0), 0u);
    EXPECT_NE(lines[0].find(file), std::string::npos) << "file not named: " << lines[0];
    for (const auto& part : c.must_name)
      EXPECT_NE(lines[0].find(part), std::string::npos) << "'" << part << "' not in: " << lines[0];
    EXPECT_TRUE(r.out.empty());
    EXPECT_EQ(dir.entries(), 1u) << "output left behind";
  }
}

INSTANTIATE_TEST_SUITE_P(
    ShipFiles, CliBadShipFile,
    ::testing::Values(
        BadShip{"TomlSyntax", replace(kValid, "length_bp = 50.0", "length_bp = = 50.0"), {}},
        BadShip{"MissingParticulars",
                replace(kValid,
                        "[particulars]\nlength_bp = 50.0\nbreadth = 10.0\ndepth = 4.0\n"
                        "draught = 2.5\n",
                        ""),
                {"particulars"}},
        BadShip{"MissingLength", replace(kValid, "length_bp = 50.0\n", ""), {"length_bp"}},
        BadShip{
            "UnknownKey", replace(kValid, "length_bp = 50.0", "lenght_bp = 50.0"), {"lenght_bp"}},
        BadShip{"WrongType", replace(kValid, "breadth = 10.0", "breadth = \"ten\""), {"breadth"}},
        BadShip{"NegativeLength",
                replace(kValid, "length_bp = 50.0", "length_bp = -50.0"),
                {"length_bp"}},
        BadShip{"NonFinite", replace(kValid, "depth = 4.0", "depth = nan"), {"depth"}},
        BadShip{
            "DraughtAboveDepth", replace(kValid, "draught = 2.5", "draught = 5.0"), {"draught"}},
        BadShip{"BlockCoefficientAboveOne",
                replace(kValid, "draught = 2.5", "draught = 2.5\nblock_coefficient = 1.3"),
                {"block_coefficient"}},
        BadShip{"NegativeMass",
                replace(kValid, "draught = 2.5", "draught = 2.5\ndisplacement = -1000.0"),
                {"displacement"}},
        BadShip{
            "UnknownHullForm", replace(kValid, "form = \"box\"", "form = \"banana\""), {"form"}},
        BadShip{"NegativeResistance",
                replace(kValid, "polynomial = [0.0, 0.0, 2500.0, 0.0, 12.0]",
                        "polynomial = [-5000.0, 0.0, 10.0]"),
                {"polynomial"}},
        BadShip{"PropellerWithoutThrust",
                replace(kValid, "kt = [0.45, -0.35, -0.15]", "kt = [-0.1, -0.35, -0.15]"),
                {"kt"}},
        BadShip{
            "PropellerTooLarge", replace(kValid, "diameter = 2.0", "diameter = 9.0"), {"diameter"}},
        BadShip{"SectionArraysOfDifferentLengths",
                replace(kSections, "area = [15.0, 24.0, 25.0, 24.0, 10.0]",
                        "area = [15.0, 24.0, 25.0, 24.0]"),
                {"area"}},
        BadShip{"SectionsNotMonotone",
                replace(kSections, "x = [-25.0, -12.5, 0.0, 12.5, 25.0]",
                        "x = [-25.0, 0.0, -12.5, 12.5, 25.0]"),
                {"x"}},
        // Fuzzed files once called valid: values outside the documented ranges, quoted as typed.
        BadShip{"AbsurdKg",
                replace(kValid, "draught = 2.5", "draught = 2.5\nkg = 1e308"),
                {"particulars.kg", "must lie in (0, 6]", "got 1e+308"}},
        BadShip{"DepthOfTwoToThe31",
                replace(kValid, "depth = 4.0", "depth = 2147483648"),
                {"particulars.depth", "must lie in [0.5, 50]", "got 2147483648"}},
        BadShip{"LengthOf1e15",
                replace(kValid, "length_bp = 50.0", "length_bp = 1e15"),
                {"particulars.length_bp", "must lie in [1, 500]", "got 1e+15"}},
        BadShip{"DenormalDraught",
                replace(kValid, "draught = 2.5", "draught = 5e-324"),
                {"particulars.draught", "got 5e-324"}},
        // Once exit 1: "internal error: Pchip: nodes must increase strictly".
        BadShip{"WigleyDenormalDraught",
                replace(replace(kValid, "draught = 2.5", "draught = 5e-324"), "form = \"box\"",
                        "form = \"wigley\""),
                {"particulars.draught", "got 5e-324"}},
        // Once a -0.42 m "free-surface correction": KM 4.58 m - GM 1.5 m is 0.42 m below KG.
        BadShip{"KgAndGmDisagree",
                replace(kValid, "draught = 2.5", "draught = 2.5\nkg = 3.5\ngm = 1.5"),
                {"particulars.gm", "disagree"}},
        // Once "valid", and Melnikov then ran for minutes.
        BadShip{"ResistancePolynomialOfAThousandCoefficients",
                replace(kValid, "polynomial = [0.0, 0.0, 2500.0, 0.0, 12.0]",
                        [] {
                          std::string p = "polynomial = [0.0, 0.0, 2500.0";
                          for (int i = 0; i < 997; ++i) p += ", 0.0";
                          return p + "]";
                        }()),
                {"resistance.polynomial", "at most 12 coefficients", "got 1000"}}),
    [](const ::testing::TestParamInfo<BadShip>& param) { return param.param.name; });

// Input files that are not regular files are refused before a byte is read: a FIFO (once a
// hang), a device (once 2 GB read, then std::bad_alloc), as the ship or as its offsets table.
TEST(CliShipFile, FifosAndDevicesAreNotRead) {
  cli_test::TempDir dir("fifo");
  const auto fifo = dir / "ship.toml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string csv_fifo = (dir / "hull.csv").string();
  ASSERT_EQ(::mkfifo(csv_fifo.c_str(), 0600), 0);
  const std::string offsets =
      replace(kValid, "form = \"box\"", "form = \"offsets\"\noffsets = \"/dev/zero\"");
  const std::string file = dir.write("offsets.toml", offsets).string();
  const std::string fifo_offsets =
      dir.write("fifo-offsets.toml", replace(offsets, "/dev/zero", "hull.csv")).string();
  const std::string out = (dir / "out").string();
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  for (const Case& c : std::vector<Case>{
           {{"ship", "check", fifo.string()},
            fifo.string() + ": ship: not a regular file (a FIFO)"},
           {{"ship", "check", file}, "/dev/zero: offsets: not a regular file (a character device)"},
           {{"surf-riding", fifo_offsets, "--lambda-over-l", "1.5", "--steepness", "0.05", "--out",
             out},
            csv_fifo + ": offsets: not a regular file (a FIFO)"}}) {
    const auto r = cli_test::run(c.args);
    EXPECT_EQ(r.exit_code, 2) << r.err;
    const auto lines = r.err_lines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0], "capsize: error: " + c.says);
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

TEST(CliShipFile, PropellerThatCannotReachTheRequestedSpeed) {
  // max_rate caps the propeller: continuing to a Froude number it cannot reach is bad input
  // naming the ship file, the key and the highest reachable Fn.
  cli_test::TempDir dir("maxrate");
  const std::string file = dir.write("slow.toml", replace(kValid, "wake_fraction = 0.10",
                                                          "wake_fraction = 0.10\nmax_rate = 2.0"))
                               .string();
  const auto r = cli_test::run({"continue", "surge-1dof", "--ship", file, "--from", "0.1", "--to",
                                "0.6", "--set", "lambda_over_l=2", "--set", "steepness=0.03",
                                "--out", (dir / "out").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("fn"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("maximum reachable Fn"), std::string::npos) << r.err;
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(CliShipFile, ValidFilesByPathWork) {
  cli_test::TempDir dir("good");
  for (const auto& text : {kValid, kSections}) {
    const std::string file = dir.write("ship.toml", text).string();
    const auto check = cli_test::run({"ship", "check", file});
    EXPECT_EQ(check.exit_code, 0) << check.err;
    EXPECT_NE(check.out.find("valid"), std::string::npos);
    const auto surf = cli_test::run(
        {"surf-riding", file, "--lambda-over-l", "1.5", "--steepness", "0.05", "--json"});
    EXPECT_EQ(surf.exit_code, 0) << surf.err;
    EXPECT_NE(surf.out.find("\"fn_cr\""), std::string::npos);
  }
}

}  // namespace
