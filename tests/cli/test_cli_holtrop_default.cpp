// The plain 100 m cargo ship of issue 19 (C_b 0.70, parametric hull, B-series propeller, no
// resistance curve) through `capsize ship check`: the Holtrop-Mennen default fits it, and the
// printed provenance names the fit's range, degree and error. A range the user stretches to
// Fn 0.7 (past Holtrop's for this C_P) is still taken, with a warning on stderr.
#include <gtest/gtest.h>

#include <string>

#include "cli_runner.hpp"

namespace {

const std::string kCargoShip = R"toml(name = "cargo-100m"
description = "A plain 100 m cargo ship, C_b 0.70 (issue 19)"
[particulars]
length_bp = 100.0
breadth = 16.0
depth = 9.0
draught = 6.5
displacement = 7462000.0  # kg: C_b 0.70 x 100 x 16 x 6.5 m^3 x 1025 kg/m^3
lcg = -1.0
gm = 1.0
[hull]
form = "parametric"
[resistance]
method = "holtrop-mennen"
[propeller]
diameter = 4.5
count = 1
pitch_ratio = 0.8
blade_area_ratio = 0.55
blades = 4
)toml";

// The number printed after `key` in the `ship check` table.
double printed(const std::string& out, const std::string& key) {
  const auto at = out.find("  " + key + " ");
  if (at == std::string::npos) {
    ADD_FAILURE() << key << " not printed:\n" << out;
    return -1.0;
  }
  return std::stod(out.substr(at + key.size() + 3));
}

TEST(CliShipHoltropDefault, PlainCargoShipIsAcceptedWithItsFitError) {
  cli_test::TempDir dir("cargo");
  const std::string file = dir.write("cargo.toml", kCargoShip).string();
  const auto r = cli_test::run({"ship", "check", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("valid"), std::string::npos);
  const double error = printed(r.out, "resistance.fit_max_relative_error");
  const double fn_max = printed(r.out, "resistance.max_froude_number");
  const double degree = printed(r.out, "resistance.degree");
  std::cout << "cargo-100m: Holtrop-Mennen fit of degree " << degree << " over Fn <= " << fn_max
            << ", max relative error " << 100.0 * error << " %\n";
  EXPECT_GT(error, 0.0);
  EXPECT_LT(error, 0.05);
  EXPECT_GE(degree, 3.0);
  EXPECT_LE(degree, 10.0);
  // C_P ~ 0.71: Holtrop & Mennen's cargo-liner to container-ship range, below the Fn 0.40 cap.
  EXPECT_GT(fn_max, 0.30);
  EXPECT_LT(fn_max, 0.40);
  EXPECT_NE(r.out.find("least-squares fit of sum_{i=2}^" + std::to_string(int(degree)) +
                       " r_i u^i over 0 < Fn <= "),
            std::string::npos);
}

TEST(CliShipHoltropDefault, FitBeyondHoltropsRangeWarns) {
  cli_test::TempDir dir("cargo-fast");
  std::string text = kCargoShip;
  const std::string method = "method = \"holtrop-mennen\"";
  text.replace(text.find(method), method.size(), method + "\nmax_froude_number = 0.7");
  const std::string file = dir.write("cargo.toml", text).string();
  const auto r = cli_test::run({"ship", "check", file});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_EQ(r.err.rfind("capsize: warning: " + file + ": resistance.fit_max_relative_error: ", 0),
            0u)
      << r.err;
  EXPECT_GT(printed(r.out, "resistance.fit_max_relative_error"), 0.05);
  EXPECT_NE(r.out.find("WARNING: the Holtrop-Mennen fit of degree"), std::string::npos);
}

}  // namespace
