// capsize surf-riding --method exact|both|simulation and capsize manifold, as users run them:
// the JSON keys against the library, grids with both thresholds and their difference, the
// manifold CSV against the pendulum's energy balance, output directories with their PNG.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "analyses/surf_riding/exact_threshold.hpp"
#include "analyses/surf_riding/melnikov.hpp"
#include "cli_runner.hpp"
#include "ship/definition/ship_file.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

json run_json(const std::vector<std::string>& args) {
  const auto r = cli_test::run(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  return json::parse(r.out);
}

bool have_matplotlib() {
  static const bool yes =
      std::system("/usr/bin/python3 -c 'import matplotlib' > /dev/null 2>&1") == 0;
  return yes;
}

TEST(CliSurfRidingExact, SingleCaseJsonKeysAreTheLibrarysValues) {
  const json j = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                           "--steepness", "0.08", "--method", "exact", "--json"});
  const ship::Ship seiner = ship::load_ship("a2-purse-seiner");
  const auto t = analyses::exact_surf_riding_threshold(
      seiner, ship::RegularWave::from_ratios(seiner.length(), 1.5, 0.08));
  EXPECT_EQ(j["method"], "exact");
  EXPECT_DOUBLE_EQ(j["fn_cr_exact"].get<double>(), t.fn_cr);
  ASSERT_EQ(j["bracket"].size(), 2u);
  EXPECT_DOUBLE_EQ(j["bracket"][0].get<double>(), t.bracket_lo);
  EXPECT_DOUBLE_EQ(j["bracket"][1].get<double>(), t.bracket_hi);
  EXPECT_LE(t.bracket_hi - t.bracket_lo, 1e-9);
  EXPECT_NEAR(t.fn_cr, 0.5 * (t.bracket_lo + t.bracket_hi), 1e-8);

  const json both = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                              "--steepness", "0.08", "--method", "both", "--json"});
  const auto m = analyses::melnikov_surf_riding_threshold(
      seiner, ship::RegularWave::from_ratios(seiner.length(), 1.5, 0.08));
  EXPECT_DOUBLE_EQ(both["fn_cr_exact"].get<double>(), t.fn_cr);
  EXPECT_DOUBLE_EQ(both["fn_cr"].get<double>(), m.fn_cr);
  // The difference of the two printed values, exactly: each of them agrees with the library to
  // 4 ulp only, which the subtraction of two numbers 1 % apart magnifies 100 times.
  EXPECT_EQ(both["difference"].get<double>(),
            both["fn_cr_exact"].get<double>() - both["fn_cr"].get<double>());
  EXPECT_NEAR(both["difference"].get<double>(), t.fn_cr - m.fn_cr, 1e-15);
}

TEST(CliSurfRidingExact, SimulationGivesTheSameKeysWithinItsTolerance) {
  const json sim = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                             "--steepness", "0.08", "--method", "simulation", "--json"});
  const json exact = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                               "--steepness", "0.08", "--method", "exact", "--json"});
  EXPECT_EQ(sim["method"], "simulation");
  const double lo = sim["bracket"][0], hi = sim["bracket"][1];
  EXPECT_LE(hi - lo, 1e-6);
  EXPECT_GE(exact["fn_cr_exact"].get<double>(), lo - 1e-9);
  EXPECT_LE(exact["fn_cr_exact"].get<double>(), hi + 1e-9);
}

TEST(CliSurfRidingExact, GridWritesBothThresholdsTheirDifferenceAndAChart) {
  cli_test::TempDir dir("exact-grid");
  const fs::path out = dir / "grid";
  const auto r = cli_test::run({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.2:1.6:0.4",
                                "--steepness", "0.05", "--method", "both", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string csv = cli_test::read_file(out / "surf_riding_threshold.csv");
  std::istringstream in(csv);
  std::string header;
  std::getline(in, header);
  for (const char* key : {"fn_cr_exact", "fn_cr", "difference", "bracket_lo", "bracket_hi"})
    EXPECT_NE(header.find(key), std::string::npos) << key;
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 2);
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "surf_riding_threshold.png"));
  }
}

TEST(CliSurfRidingExact, GridOnTwoThreadsEqualsOneThread) {
  // Each lambda/L line is one task (analyses/parallel/parallel_for.hpp): the results must not
  // depend on the number of threads or on which thread solved a line.
  const std::vector<std::string> grid{"surf-riding", "a2-purse-seiner", "--lambda-over-l",
                                      "1.2:1.6:0.4", "--steepness",     "0.05:0.06:0.01",
                                      "--method",    "exact",           "--json"};
  auto with_threads = [&](const char* n) {
    auto args = grid;
    args.insert(args.end(), {"--threads", n});
    return run_json(args);
  };
  const json one = with_threads("1"), two = with_threads("2");
  EXPECT_EQ(one, two);
  EXPECT_EQ(two["failures"], 0);
  EXPECT_EQ(two["fn_cr_exact"].size(), 2u);
}

TEST(CliSurfRidingExact, CheckpointResumesAnInterruptedGridWithIdenticalResults) {
  cli_test::TempDir dir("checkpoint");
  const std::string file = (dir / "grid.jsonl").string();
  const std::vector<std::string> grid{"surf-riding",
                                      "a2-purse-seiner",
                                      "--lambda-over-l",
                                      "1.2:1.6:0.2",
                                      "--steepness",
                                      "0.05:0.06:0.01",
                                      "--method",
                                      "exact",
                                      "--json",
                                      "--checkpoint",
                                      file};
  const json complete = run_json(grid);
  // Header and one line per lambda/L.
  std::vector<std::string> lines;
  {
    std::istringstream in(cli_test::read_file(file));
    for (std::string line; std::getline(in, line);) lines.push_back(line);
  }
  ASSERT_EQ(lines.size(), 4u);
  // Interrupted after the first line, while writing the second: header, one record, half a line.
  // The kept record is marked (its first fn_cr_exact set to 0.125) to see that it is reused,
  // not recomputed.
  // (The lines are in the order the worker threads finished them: any task may come first.)
  json first = json::parse(lines[1]);
  const std::size_t task = first["task"];
  ASSERT_LT(task, 3u);
  const double original = first["record"]["cases"][0][5];
  first["record"]["cases"][0][5] = 0.125;
  {
    std::ofstream cut(file, std::ios::trunc);
    cut << lines[0] << '\n' << first.dump() << '\n' << lines[2].substr(0, lines[2].size() / 2);
  }
  const auto again = cli_test::run(grid);
  ASSERT_EQ(again.exit_code, 0) << again.err;
  // It says so: the cut line dropped (its task redone), one of the three lines resumed.
  EXPECT_EQ(again.err_lines(),
            (std::vector<std::string>{"capsize: " + file +
                                          ": line 3 was cut short by an interruption: dropped, "
                                          "its task is redone",
                                      "capsize: resumed 1 of 3 lambda/L lines from " + file}));
  json resumed = json::parse(again.out);
  EXPECT_EQ(resumed["fn_cr_exact"][task][0], 0.125);
  resumed["fn_cr_exact"][task][0] = original;
  EXPECT_EQ(resumed, complete);  // the recomputed lines bit-identical
  std::istringstream in(cli_test::read_file(file));
  int count = 0;
  for (std::string line; std::getline(in, line);) ++count;
  EXPECT_EQ(count, 4);

  // The same file for another run (method, grid) is refused before anything is computed.
  auto other = grid;
  other[7] = "simulation";
  const auto r = cli_test::run(other);
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--checkpoint"), std::string::npos);
  EXPECT_NE(r.err.find("different run"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
}

TEST(CliSurfRidingExact, UnknownMethodIsAnInputError) {
  const auto r = cli_test::run({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                                "--steepness", "0.08", "--method", "heteroclinic"});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--method"), std::string::npos);
  EXPECT_TRUE(r.out.empty());
}

TEST(CliManifold, PendulumUnstableManifoldCsvAndDirectory) {
  // x'' + a x' + sin x = g at a = 0.3, g = 0.2: the branches of the saddle x = pi - asin g end
  // in the neighbourhood of the stable equilibrium (each well's lift).
  const double pi = 3.14159265358979323846;
  const std::string x0 = std::to_string(pi - 0.2) + ",0";
  const auto r = cli_test::run({"manifold", "pendulum", "--set", "a=0.3", "--set", "g=0.2", "--x0",
                                x0, "--target", std::to_string(std::asin(0.2)) + ",0", "--radius",
                                "1e-3", "--spacing", "0.01"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "branch,arclength,t,x,v");
  // Along the branch the energy E = v^2/2 - cos x - g x falls at the rate a v^2 (dE/dt =
  // -a v^2): check it is non-increasing along the CSV rows of each branch.
  double last_e = 0.0, last_branch = 0.0;
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    // Columns branch, arclength, t (-inf at the saddle itself), x, v.
    std::vector<double> f;
    std::istringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) f.push_back(std::stod(cell));
    ASSERT_EQ(f.size(), 5u) << line;
    const double b = f[0], x = f[3], v = f[4];
    const double e = 0.5 * v * v - std::cos(x) - 0.2 * x;
    if (b == last_branch && rows > 0) {
      EXPECT_LE(e, last_e + 1e-9);
    }
    last_e = e;
    last_branch = b;
    ++rows;
  }
  EXPECT_GT(rows, 100);

  cli_test::TempDir dir("manifold");
  const fs::path out = dir / "w";
  const auto d =
      cli_test::run({"manifold", "pendulum", "--set", "a=0.3", "--set", "g=0.2", "--x0", x0,
                     "--target", std::to_string(std::asin(0.2)) + ",0", "--out", out.string()});
  ASSERT_EQ(d.exit_code, 0) << d.err;
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  ASSERT_EQ(meta["results"]["branches"].size(), 2u);
  for (const auto& b : meta["results"]["branches"])
    EXPECT_EQ(b["fate"], "converged to equilibrium");
  EXPECT_TRUE(fs::exists(out / "manifold.csv"));
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "manifold.png"));
  }
}

TEST(CliManifold, BadFlagsAreInputErrors) {
  for (const auto& args :
       std::vector<std::vector<std::string>>{{"manifold", "pendulum", "--kind", "sideways"},
                                             {"manifold", "pendulum", "--x0", "1,2,3"},
                                             {"manifold", "pendulum", "--boundary", "y<3"},
                                             {"manifold", "pendulum", "--max-time", "-1"}}) {
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << args.back() << ": " << r.err;
    EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
  }
}

}  // namespace
