// Bad input through the real program: every case must exit 2 (input) or 3 (numerics) with
// exactly one line on stderr that names the flag or file, the offending key or value and the
// reason, print nothing on stdout, and leave no output directory and no partial files behind.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_runner.hpp"

namespace {

struct BadInput {
  std::string name;
  std::vector<std::string> args;  // "{OUT}" is replaced by an output directory in a temp dir
  int exit_code;
  std::vector<std::string> must_name;  // substrings of the error line
};

void PrintTo(const BadInput& c, std::ostream* os) {
  *os << c.name;
}

class CliBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(CliBadInput, OneLineErrorAndNoOutput) {
  const BadInput& c = GetParam();
  cli_test::TempDir dir("bad");
  const std::string out = (dir / "results").string();
  std::vector<std::string> args;
  for (const auto& a : c.args) args.push_back(a == "{OUT}" ? out : a);

  const auto r = cli_test::run(args);
  EXPECT_EQ(r.exit_code, c.exit_code) << r.err;
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_EQ(lines[0].rfind("capsize: error: ", 0), 0u) << lines[0];
  for (const auto& part : c.must_name)
    EXPECT_NE(lines[0].find(part), std::string::npos) << "'" << part << "' not in: " << lines[0];
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_EQ(dir.entries(), 0u) << "output left behind in " << dir.path();
}

const std::vector<std::string> kSurf = {"surf-riding", "a2-purse-seiner"};

std::vector<std::string> surf(std::vector<std::string> extra) {
  std::vector<std::string> args = kSurf;
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

INSTANTIATE_TEST_SUITE_P(
    Flags, CliBadInput,
    ::testing::Values(
        BadInput{"NoSubcommand", {}, 2, {"SUBCOMMAND", "missing", "models"}},
        BadInput{"UnknownSubcommand", {"frobnicate"}, 2, {"frobnicate", "unknown subcommand"}},
        BadInput{"UnknownFlag", {"models", "--frob"}, 2, {"--frob"}},
        BadInput{"MissingSteepness", surf({"--lambda-over-l", "1.5"}), 2, {"--steepness"}},
        BadInput{"SteepnessNotANumber",
                 surf({"--lambda-over-l", "1.5", "--steepness", "abc", "--out", "{OUT}"}),
                 2,
                 {"--steepness", "abc", "not a number"}},
        BadInput{"SteepnessAboveBreakingLimit",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0.2", "--out", "{OUT}"}),
                 2,
                 {"--steepness", "0.2", "breaking limit"}},
        BadInput{"SteepnessZero",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0"}),
                 2,
                 {"--steepness", "> 0"}},
        BadInput{"SteepnessNegativeInRange",
                 surf({"--lambda-over-l", "1.5", "--steepness", "-0.01:0.1:0.01"}),
                 2,
                 {"--steepness", "-0.01", "> 0"}},
        BadInput{"LambdaOverLZero",
                 surf({"--lambda-over-l", "0", "--steepness", "0.1", "--out", "{OUT}"}),
                 2,
                 {"--lambda-over-l", "lambda/L"}},
        BadInput{"LambdaRangeReversed",
                 surf({"--lambda-over-l", "3.0:1.0:0.025", "--steepness", "0.1"}),
                 2,
                 {"--lambda-over-l", "3.0:1.0:0.025", "greater"}},
        BadInput{"RangeStepZero",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0.03:0.15:0", "--out", "{OUT}"}),
                 2,
                 {"--steepness", "0.03:0.15:0", "step"}},
        BadInput{"RangeStepNegative",
                 surf({"--lambda-over-l", "1.0:3.0:-0.025", "--steepness", "0.1"}),
                 2,
                 {"--lambda-over-l", "step"}},
        BadInput{"RangeNotNumeric",
                 surf({"--lambda-over-l", "1.0:three:0.025", "--steepness", "0.1"}),
                 2,
                 {"--lambda-over-l", "three", "not a number"}},
        BadInput{"UnknownMethod",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0.1", "--method", "guess"}),
                 2,
                 {"--method", "guess", "melnikov"}},
        BadInput{"UnknownShipName",
                 {"surf-riding", "no-such-ship", "--lambda-over-l", "1.5", "--steepness", "0.1",
                  "--out", "{OUT}"},
                 2,
                 {"no-such-ship"}},
        BadInput{
            "ShipFileMissing", {"ship", "check", "/no/such/ship.toml"}, 2, {"/no/such/ship.toml"}},
        BadInput{"ShipCheckWithoutShip", {"ship", "check"}, 2, {"SHIP"}},
        BadInput{"ShipWithoutSubcommand", {"ship"}, 2, {"ship", "SUBCOMMAND", "check"}},
        BadInput{"ShipUnknownSubcommand",
                 {"ship", "inspect", "box-barge"},
                 2,
                 {"ship", "SUBCOMMAND", "check"}},
        BadInput{
            "OutParentMissing",
            surf({"--lambda-over-l", "1.5", "--steepness", "0.1", "--out", "/no/such/parent/out"}),
            2,
            {"--out", "/no/such/parent/out", "does not exist"}},
        BadInput{"ContinueUnknownModel",
                 {"continue", "nosuch", "--from", "0", "--to", "1"},
                 2,
                 {"nosuch", "unknown model", "cusp"}},
        BadInput{
            "ContinueUnknownParameter",
            {"continue", "cusp", "--param", "nu", "--from", "0", "--to", "1", "--out", "{OUT}"},
            2,
            {"--param", "nu", "lambda"}},
        BadInput{"ContinueSetWithoutEquals",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--set", "lambda"},
                 2,
                 {"--set", "lambda", "NAME=VALUE"}},
        BadInput{"ContinueSetUnknownName",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--set", "kappa=2"},
                 2,
                 {"--set", "kappa"}},
        BadInput{"ContinueSetNotANumber",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--set", "lambda=big"},
                 2,
                 {"--set", "big", "not a number"}},
        BadInput{"ContinueFromNotANumber",
                 {"continue", "cusp", "--from", "x0", "--to", "1"},
                 2,
                 {"--from", "x0"}},
        BadInput{"ContinueEmptyInterval",
                 {"continue", "cusp", "--from", "1", "--to", "1", "--out", "{OUT}"},
                 2,
                 {"--to", "equals --from"}},
        BadInput{"ContinueMissingTo", {"continue", "cusp", "--from", "1"}, 2, {"--to"}},
        BadInput{"ContinueSizeOnUnsizedModel",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--size", "10"},
                 2,
                 {"--size", "cusp"}},
        BadInput{"ContinueSizeNotAnInteger",
                 {"continue", "bratu", "--from", "0", "--to", "1", "--size", "ten"},
                 2,
                 {"--size", "ten", "integer"}},
        BadInput{"ContinueNegativeStep",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--ds", "-0.1"},
                 2,
                 {"--ds", "-0.1", "> 0"}},
        BadInput{"ContinuePointBudgetTooSmall",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--max-points", "1"},
                 2,
                 {"--max-points", "1"}},
        BadInput{"ContinueUnknownComponent",
                 {"continue", "lorenz", "--from", "0", "--to", "30", "--component", "w", "--out",
                  "{OUT}"},
                 2,
                 {"--component", "w", "x, y, z"}},
        BadInput{"ContinueShipOnTestbedModel",
                 {"continue", "cusp", "--from", "0", "--to", "1", "--ship", "box-barge"},
                 2,
                 {"--ship", "box-barge", "not a ship model"}},
        // Numerical failure: no Bratu solution exists beyond the fold lambda* = 3.51, so the
        // first Newton solve fails; exit 3, and nothing was computed to keep.
        BadInput{
            "ContinueNoEquilibriumAtStart",
            {"continue", "bratu", "--size", "20", "--from", "5", "--to", "6", "--out", "{OUT}"},
            3,
            {"failed"}}),
    [](const ::testing::TestParamInfo<BadInput>& param) { return param.param.name; });

// Documented ranges of flags (README, "Ranges of inputs"): values that were once accepted, or
// rejected with a wrong message, must give exit 2 and one line quoting the value as typed.
std::vector<std::string> surf_lambda(const std::string& lambda_over_l) {
  return surf({"--lambda-over-l", lambda_over_l, "--steepness", "0.05", "--out", "{OUT}"});
}

INSTANTIATE_TEST_SUITE_P(
    Ranges, CliBadInput,
    ::testing::Values(
        // Once exit 0 with Fn_cr 4e-6 to 9.4, exit 3, and "wave: inf: must be > 0".
        BadInput{"LambdaOverLThousandth",
                 surf_lambda("0.001"),
                 2,
                 {"--lambda-over-l: 0.001: ", "[0.2, 10]"}},
        BadInput{
            "LambdaOverLTiny", surf_lambda("1e-10"), 2, {"--lambda-over-l: 1e-10: ", "[0.2, 10]"}},
        BadInput{"LambdaOverLThousand", surf_lambda("1000"), 2, {"--lambda-over-l: 1000: "}},
        BadInput{"LambdaOverLMillion", surf_lambda("1e6"), 2, {"--lambda-over-l: 1e6: "}},
        BadInput{"LambdaOverLHuge", surf_lambda("1e308"), 2, {"--lambda-over-l: 1e308: "}},
        BadInput{
            "LambdaOverLOfSimulate",
            {"simulate", "a2-purse-seiner", "--model", "4dof", "--fn", "0.3", "--heading-deg", "0",
             "--lambda-over-l", "50", "--steepness", "0.05", "--t-end", "10", "--out", "{OUT}"},
            2,
            {"--lambda-over-l: 50: ", "[0.2, 10]"}},
        BadInput{"SteepnessOfChartAtBreaking",
                 {"chart", "a2-purse-seiner", "--lambda-over-l", "1.5", "--steepness", "0.15",
                  "--heading-deg", "0:10:10", "--fn", "0.3:0.4:0.1", "--out", "{OUT}"},
                 2,
                 {"--steepness: 0.15: ", "(0, 0.142857)", "breaking"}},
        // Once ignored: no files and exit 0.
        BadInput{"OutEmpty",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0.05", "--out", ""}),
                 2,
                 {"--out", "must name a directory"}},
        // Once "--out: : is required".
        BadInput{"ChartWithoutOut",
                 {"chart", "a2-purse-seiner", "--lambda-over-l", "1.5", "--steepness", "0.05",
                  "--heading-deg", "0:10:10", "--fn", "0.3:0.4:0.1"},
                 2,
                 {"capsize: error: --out: is required"}},
        // Once the range [0 - 1.79769e+308] of CLI11.
        BadInput{"ThreadsNegative",
                 surf({"--lambda-over-l", "1.5", "--steepness", "0.05", "--threads", "-1"}),
                 2,
                 {"--threads: -1: must be between 0 and 1024"}},
        // Once taken silently, the last one winning.
        BadInput{"SetTwice",
                 {"continue", "lorenz", "--param", "beta", "--from", "1", "--to", "2", "--set",
                  "rho=28", "--set", "rho=29", "--out", "{OUT}"},
                 2,
                 {"--set: rho=29: rho is already set by --set rho=28"}},
        BadInput{"ManifoldSetTwice",
                 {"manifold", "pendulum", "--set", "a=0.3", "--set", "a=0.2", "--out", "{OUT}"},
                 2,
                 {"--set: a=0.2: a is already set by --set a=0.3"}},
        // Once "--period-law: 2.000000: gives a period <= 0".
        BadInput{"PeriodLawNegativePeriod",
                 {"sweep", "kreuzer-wendt-ship-c", "--model", "4dof", "--fn", "0.27", "--heights",
                  "1:2:1", "--period-law", "4.6,-10,1", "--out", "{OUT}"},
                 2,
                 {"--period-law: 4.6,-10,1: ", "T = -5.4 s", "H = 2 m"}},
        // Once "name: missing" (the directory read as an empty TOML file).
        BadInput{"ShipIsADirectory",
                 {"ship", "check", "/tmp"},
                 2,
                 {"capsize: error: /tmp: ship: not a regular file (a directory)"}},
        // Once 2 GB read, then std::bad_alloc (exit 1); /dev/urandom hung.
        BadInput{"ShipIsDevZero",
                 {"surf-riding", "/dev/zero", "--lambda-over-l", "1.5", "--steepness", "0.05",
                  "--out", "{OUT}"},
                 2,
                 {"/dev/zero: ship: not a regular file (a character device)"}},
        BadInput{"ShipIsDevUrandom",
                 {"ship", "check", "/dev/urandom"},
                 2,
                 {"/dev/urandom: ship: not a regular file (a character device)"}},
        // Once "valid" with GM -95.8 m on the 3.07 m deep purse seiner.
        BadInput{"KgFarAboveTheDeck",
                 {"ship", "check", "a2-purse-seiner", "--kg", "99"},
                 2,
                 {"--kg: 99: must lie in (0, 4.605]", "builtin:a2-purse-seiner"}}),
    [](const ::testing::TestParamInfo<BadInput>& param) { return param.param.name; });

TEST(CliOutput, RefusesToReplaceAForeignDirectoryOrAFile) {
  cli_test::TempDir dir("foreign");
  std::filesystem::create_directories(dir / "thesis");
  dir.write("thesis/chapter1.tex", "precious");
  const auto r = cli_test::run(
      {"continue", "cusp", "--from", "0", "--to", "1", "--out", (dir / "thesis").string()});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("not written by capsize"), std::string::npos) << r.err;
  EXPECT_EQ(cli_test::read_file(dir / "thesis/chapter1.tex"), "precious");
  EXPECT_EQ(dir.entries(), 1u);

  dir.write("file", "x");
  const auto f = cli_test::run(
      {"continue", "cusp", "--from", "0", "--to", "1", "--out", (dir / "file").string()});
  EXPECT_EQ(f.exit_code, 2);
  EXPECT_NE(f.err.find("not a directory"), std::string::npos) << f.err;
  EXPECT_EQ(dir.entries(), 2u);
}

TEST(CliOutput, HelpAndVersionExitZero) {
  const auto help = cli_test::run({"--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("surf-riding"), std::string::npos);
  const auto version = cli_test::run({"--version"});
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_FALSE(version.out.empty());
}

}  // namespace
