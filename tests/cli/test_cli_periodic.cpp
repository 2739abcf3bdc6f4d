// capsize continue MODEL --periodic: orbit families as users run them, checked against closed
// forms (Stuart-Landau) and against the defining property of the special points (a located
// period doubling has a Floquet multiplier at -1).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

#include "cli_runner.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    EXPECT_NE(it, header.end()) << name;
    return static_cast<std::size_t>(it - header.begin());
  }
  double number(std::size_t row, const std::string& name) const {
    return std::stod(rows.at(row).at(column(name)));
  }
};

Csv read_csv(const fs::path& file) {
  Csv csv;
  std::istringstream in(cli_test::read_file(file));
  std::string line;
  auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::istringstream s(l);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    if (!l.empty() && l.back() == ',') cells.emplace_back();  // a trailing empty cell
    return cells;
  };
  if (std::getline(in, line)) csv.header = split(line);
  while (std::getline(in, line)) csv.rows.push_back(split(line));
  return csv;
}

TEST(CliPeriodic, StuartLandauOrbitsAreTheClosedForm) {
  // x' = mu x - omega y - x r^2, y' = omega x + mu y - y r^2: for mu > 0 the orbit r = sqrt(mu),
  // period 2 pi / omega, multipliers 1 and exp(-2 mu T).
  cli_test::TempDir dir("periodic");
  const fs::path out = dir / "sl";
  const auto r =
      cli_test::run({"continue", "stuart-landau", "--param", "mu", "--from", "-0.5", "--to", "1",
                     "--set", "omega=2", "--periodic", "--ntst", "20", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("periodic orbits:"), std::string::npos) << r.out;

  const Csv orbits = read_csv(out / "orbits.csv");
  const Csv multipliers = read_csv(out / "multipliers.csv");
  ASSERT_GT(orbits.rows.size(), 5u);
  ASSERT_EQ(multipliers.rows.size(), orbits.rows.size());
  const double T = std::numbers::pi;  // 2 pi / omega
  double last_mu = 0.0;
  for (std::size_t i = 0; i < orbits.rows.size(); ++i) {
    const double mu = orbits.number(i, "mu");
    EXPECT_NEAR(orbits.number(i, "period"), T, 1e-10) << i;
    EXPECT_NEAR(orbits.number(i, "amplitude"), std::sqrt(std::max(mu, 0.0)), 1e-8) << i;
    EXPECT_LT(multipliers.number(i, "trivial_multiplier_error"), 1e-9) << i;
    // Sorted by decreasing modulus: the trivial multiplier first, then exp(-2 mu T).
    EXPECT_NEAR(multipliers.number(i, "modulus_1"), 1.0, 1e-9) << i;
    EXPECT_NEAR(multipliers.number(i, "log_modulus_2"), -2.0 * mu * T, 1e-8 * (1 + mu)) << i;
    last_mu = mu;
  }
  EXPECT_NEAR(last_mu, 1.0, 1e-12);  // stopped at the bound

  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["orbits"]["points"].get<std::size_t>(), orbits.rows.size());
  EXPECT_EQ(meta["orbit_settings"]["ntst"], 20);
  EXPECT_GT(meta["timings_s"]["orbits"].get<double>(), 0.0);
  for (const char* f : {"orbit_special_points.csv", "orbit_profiles.csv", "orbit_plot.json"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
}

TEST(CliPeriodic, ForcedMathieuPeriodDoublingsHaveMultiplierMinusOne) {
  // The upright state of the damped Mathieu oscillator is a pi-periodic orbit; it loses and
  // regains stability through period doublings at the edges of the first instability tongue.
  cli_test::TempDir dir("periodic");
  const fs::path out = dir / "mathieu";
  const auto r =
      cli_test::run({"continue", "mathieu", "--param", "a", "--from", "0.1", "--to", "2", "--set",
                     "q=0.3", "--set", "zeta=0.05", "--periodic", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Csv orbits = read_csv(out / "orbits.csv");
  const Csv multipliers = read_csv(out / "multipliers.csv");
  const std::size_t type = orbits.column("type");
  int period_doublings = 0;
  for (std::size_t i = 0; i < orbits.rows.size(); ++i) {
    if (orbits.rows[i].at(type) != "PD") continue;
    ++period_doublings;
    // The multiplier of largest modulus sits at -1: modulus 1, argument pi.
    EXPECT_NEAR(multipliers.number(i, "modulus_1"), 1.0, 1e-7) << i;
    EXPECT_NEAR(std::abs(multipliers.number(i, "argument_1")), std::numbers::pi, 1e-7) << i;
  }
  EXPECT_EQ(period_doublings, 2);
}

TEST(CliPeriodic, NoHopfPointKeepsTheEquilibriaAndExits3) {
  cli_test::TempDir dir("periodic");
  const fs::path out = dir / "roessler";
  const auto r = cli_test::run({"continue", "roessler", "--param", "c", "--from", "2", "--to", "3",
                                "--periodic", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("no Hopf point"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(out / "branch.csv"));
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_NE(meta["orbit_failure"].get<std::string>().find("no Hopf point"), std::string::npos);
}

TEST(CliPeriodic, BadCollocationDegreeIsAnInputError) {
  cli_test::TempDir dir("periodic");
  const fs::path out = dir / "sl";
  const auto r = cli_test::run({"continue", "stuart-landau", "--param", "mu", "--from", "-0.5",
                                "--to", "1", "--periodic", "--ncol", "9", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--ncol"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
