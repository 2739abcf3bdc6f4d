// `capsize simulate` as users run it: CSV on stdout against a closed form, --out DIR (CSV +
// metadata, all or nothing), --json, bad input (exit 2, no output), a failing integration
// (exit 3, the series up to the failure kept).
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analyses/simulation/time_series.hpp"
#include "cli_runner.hpp"
#include "cont/testbed/testbed.hpp"
#include "ship/waves/irregular_wave.hpp"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::vector<std::vector<double>> parse_csv(const std::string& text, std::string* header) {
  std::istringstream in(text);
  std::getline(in, *header);
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<double> row;
    std::stringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

TEST(CliSimulate, CsvOnStdoutMatchesClosedForm) {
  // cusp with mu = lambda = 0: x' = -x^3, x(t) = x0 / sqrt(1 + 2 x0^2 t).
  const auto r =
      cli_test::run({"simulate", "cusp", "--set", "mu=0", "--set", "lambda=0", "--x0", "2",
                     "--t-end", "3", "--dt", "0.5", "--rtol", "1e-10", "--atol", "1e-12"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  std::string header;
  const auto rows = parse_csv(r.out, &header);
  EXPECT_EQ(header, "t,x");
  ASSERT_EQ(rows.size(), 7u);
  for (const auto& row : rows)
    EXPECT_NEAR(row[1], 2.0 / std::sqrt(1.0 + 8.0 * row[0]), 1e-8) << row[0];
  EXPECT_EQ(rows.back()[0], 3.0);
}

TEST(CliSimulate, OutWritesTimeSeriesAndMetadata) {
  cli_test::TempDir dir("simulate");
  const fs::path out = dir / "lorenz";
  const auto r = cli_test::run({"simulate", "lorenz", "--set", "rho=28", "--x0", "1,1,1", "--t-end",
                                "2", "--dt", "0.01", "--method", "adams", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_NE(r.out.find("written to"), std::string::npos);
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  EXPECT_EQ(header, "t,x,y,z");
  ASSERT_EQ(rows.size(), 201u);
  EXPECT_EQ(rows.front(), (std::vector<double>{0.0, 1.0, 1.0, 1.0}));
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["command"], "simulate");
  EXPECT_EQ(meta["inputs"]["parameters"]["rho"], 28.0);
  EXPECT_EQ(meta["settings"]["method"], "Adams");
  EXPECT_TRUE(meta["results"]["complete"].get<bool>());
  EXPECT_EQ(meta["results"]["samples"], 201);
  EXPECT_GT(meta["results"]["internal_steps"].get<long>(), 10);
  EXPECT_EQ(dir.entries(), 1u);  // no staging directory left beside it
  // The program prints what the library computes, digit for digit (shortest round-trip form):
  // the numbers themselves are validated in tests/continuation/test_integrate_*.
  const auto lorenz = cont::find_testbed_model("lorenz").make(0);
  cont::Vec p = lorenz->parameters().defaults();
  p[lorenz->parameters().index("rho")] = 28.0;
  analyses::SimulationSettings settings;
  settings.t_end = 2.0;
  settings.dt = 0.01;
  settings.integrator.method = cont::IntegrationMethod::Adams;
  const auto series = analyses::simulate(*lorenz, p, cont::Vec::Ones(3), settings);
  ASSERT_EQ(series.size(), rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    EXPECT_EQ(rows[k][0], series.t[k]);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(rows[k][static_cast<std::size_t>(i + 1)], series.x[k][i]);
  }
}

TEST(CliSimulate, JsonHoldsTheSeries) {
  // cusp with mu = 0, lambda = 1: x' = x - x^3, x(t) = x0 e^t / sqrt(1 - x0^2 + x0^2 e^(2t)).
  const auto r = cli_test::run({"simulate", "cusp", "--set", "mu=0", "--set", "lambda=1", "--x0",
                                "0.1", "--t-end", "1", "--dt", "0.25", "--rtol", "1e-10", "--atol",
                                "1e-12", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["state_names"], json({"x"}));
  EXPECT_EQ(j["t"], json({0.0, 0.25, 0.5, 0.75, 1.0}));
  EXPECT_EQ(j["parameters"]["lambda"], 1.0);
  EXPECT_TRUE(j["results"]["complete"].get<bool>());
  ASSERT_EQ(j["x"].size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double t = j["t"][k], e = std::exp(t);
    EXPECT_NEAR(j["x"][k][0].get<double>(), 0.1 * e / std::sqrt(1.0 - 0.01 + 0.01 * e * e), 1e-9);
  }
}

TEST(CliSimulate, BadInputExitsTwoWithoutOutput) {
  cli_test::TempDir dir("simulate-bad");
  const std::string out = (dir / "out").string();
  const std::vector<std::vector<std::string>> cases = {
      {"simulate", "lorenz", "--x0", "1,2", "--t-end", "1", "--out", out},
      {"simulate", "lorenz", "--x0", "1,2,x", "--t-end", "1", "--out", out},
      {"simulate", "lorenz", "--t-end", "-1", "--out", out},
      {"simulate", "lorenz", "--t-end", "1", "--dt", "0", "--out", out},
      {"simulate", "lorenz", "--t-end", "1", "--method", "rk4", "--out", out},
      {"simulate", "lorenz", "--t-end", "1", "--rtol", "2", "--out", out},
      {"simulate", "lorenz", "--t-end", "1", "--set", "nosuch=1", "--out", out},
      {"simulate", "nosuch", "--t-end", "1", "--out", out},
  };
  for (const auto& args : cases) {
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << args[2] << ' ' << args[3] << ": " << r.err;
    EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(dir.entries(), 0u) << r.err;
  }
}

TEST(CliSimulate, FailedIntegrationExitsThreeAndKeepsTheSeries) {
  cli_test::TempDir dir("simulate-fail");
  const fs::path out = dir / "run";
  const auto r =
      cli_test::run({"simulate", "lorenz", "--set", "rho=28", "--x0", "1,1,1", "--t-end", "100",
                     "--dt", "0.001", "--max-steps", "40", "--out", out.string()});
  EXPECT_EQ(r.exit_code, 3) << r.err;
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("step budget of 40"), std::string::npos) << r.err;
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_FALSE(meta["results"]["complete"].get<bool>());
  EXPECT_EQ(meta["results"]["internal_steps"], 40);
  const double reached = meta["results"]["t_reached"];
  EXPECT_GT(reached, 0.0);
  EXPECT_LT(reached, 100.0);
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  EXPECT_EQ(rows.size(), meta["results"]["samples"].get<std::size_t>());
  EXPECT_EQ(rows.back()[0], reached);
}

TEST(CliSimulate, ShipModelReportsItsPeriodicCoordinate) {
  cli_test::TempDir dir("simulate-ship");
  const fs::path out = dir / "surge";
  const auto r = cli_test::run({"simulate", "surge-1dof", "--ship", "a2-purse-seiner", "--x0",
                                "0,5", "--t-end", "100", "--dt", "10", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["ship"], "a2-purse-seiner");
  ASSERT_EQ(meta["state"]["periodic_coordinates"].size(), 1u);
  EXPECT_EQ(meta["state"]["periodic_coordinates"][0]["name"], "xi_over_lambda");
  EXPECT_FALSE(meta["state"]["periodic_coordinates"][0]["wrapped"].get<bool>());
}

}  // namespace

// `capsize simulate SHIP --model 4dof`: a run overtaken by the waves, a surf-riding run started
// on the trough-side equilibrium, a capsize from a large initial heel; bad flags.
namespace {

json four_dof_json(const std::vector<std::string>& extra) {
  std::vector<std::string> args{
      "simulate", "son-nomoto-container", "--model", "4dof", "--lambda-over-l", "1.5", "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = cli_test::run(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

}  // namespace

TEST(CliSimulateFourDof, WritesSeriesAndClassifiesTheRun) {
  cli_test::TempDir dir("simulate-4dof");
  const fs::path out = dir / "run";
  const auto r =
      cli_test::run({"simulate", "son-nomoto-container", "--model", "4dof", "--fn", "0.2",
                     "--heading-deg", "-10", "--lambda-over-l", "1.5", "--steepness", "0.03",
                     "--t-end", "160", "--dt", "0.5", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(": periodic"), std::string::npos) << r.out;
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  const json& res = meta["results"];
  EXPECT_EQ(res["outcome"], "periodic");
  // Slower than the wave (c = sqrt(g lambda / 2 pi) = 20.2 m/s at 1.5 x 175 m): the ship falls
  // back by (c - u cos chi) per second, u between 0.3 c and 0.5 c (the surge oscillates about
  // Fn sqrt(gL) = 8.3 m/s): over the last quarter (40 s) by 1.3 to 2.2 wavelengths.
  const double c = res["celerity"];
  EXPECT_NEAR(c, std::sqrt(9.80665 * 262.5 / (2.0 * M_PI)), 1e-9);
  const double lo = -40.0 * (c - 0.3 * c * std::cos(0.1745)) / 262.5;
  const double hi = -40.0 * (c - 0.5 * c * std::cos(0.1745)) / 262.5;
  EXPECT_GT(res["last_quarter_advance"].get<double>(), lo);
  EXPECT_LT(res["last_quarter_advance"].get<double>(), hi);
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  EXPECT_EQ(header, "t,xi_over_lambda,u,v,chi,r,phi,p,delta");
  ASSERT_EQ(rows.size(), 321u);
  EXPECT_DOUBLE_EQ(rows.back()[0], 160.0);
  // The PNG is drawn when matplotlib is available, and then listed.
  const bool png = fs::exists(out / "timeseries.png");
  EXPECT_EQ(png, meta["outputs"].dump().find("timeseries.png") != std::string::npos);
  // The autopilot holds the course within a few degrees in these gentle waves.
  EXPECT_LT(res["max_heading_deviation_deg"].get<double>(), 10.0);
  std::cout << "[ 4dof CLI ] Fn 0.2, chi_c -10 deg, H/lambda 0.03: periodic, max |phi| "
            << res["max_abs_roll_deg"] << " deg, max |chi - chi_c| "
            << res["max_heading_deviation_deg"] << " deg, " << res["internal_steps"] << " steps\n";
}

TEST(CliSimulateFourDof, FastShipIsCapturedByAWave) {
  // Fn 0.35 (calm-water speed 14.5 m/s) in waves of celerity 20.2 m/s, H/lambda 0.03: the surge
  // force exceeds T - R at the celerity (surf-riding exists above Fn 0.30 at this steepness, see
  // tests/ship/test_four_dof.cpp), and the ship, started on a crest, ends up riding one wave.
  const json j = four_dof_json({"--fn", "0.35", "--heading-deg", "-5", "--steepness", "0.03"});
  const json& res = j["results"];
  EXPECT_EQ(res["outcome"], "surf-riding");
  EXPECT_LT(res["last_quarter_span"].get<double>(), 0.25);
  // It moves with the wave: speed along the wave direction u cos chi - v sin chi near c.
  const json& x = res["final_state"];
  const double chi = x[3];
  const double along = x[1].get<double>() * std::cos(chi) - x[2].get<double>() * std::sin(chi);
  EXPECT_NEAR(along / res["celerity"].get<double>(), 1.0, 0.03);
}

TEST(CliSimulateFourDof, BroachingToPortEndsInCapsizeToStarboard) {
  // The sequence of seed 002's broaching capsize (digest 6.1, run E1, course to port of the
  // waves): captured on the downslope, the ship yaws to port although the autopilot holds hard
  // starboard rudder, and capsizes to starboard. This low-GM ship (GM 0.3 m) does so at
  // Fn 0.4, chi_c -20 deg, H/lambda 0.05.
  const json j = four_dof_json({"--fn", "0.4", "--heading-deg", "-20", "--steepness", "0.05"});
  const json& res = j["results"];
  EXPECT_EQ(res["outcome"], "capsize");
  ASSERT_TRUE(res["broaching_time"].is_number());
  EXPECT_LT(res["broaching_time"].get<double>(), res["capsize_time"].get<double>());
  const json& x = res["final_state"];
  const double xi = x[0].get<double>() - std::round(x[0].get<double>());
  EXPECT_LT(xi, 0.0);  // on the downslope, -1/2 < xi_G/lambda < 0
  EXPECT_LT(x[3].get<double>() * 180.0 / M_PI, -20.0 - 30.0);  // yawed to port
  EXPECT_GT(x[7].get<double>(), 0.0);                          // starboard rudder
  EXPECT_NEAR(x[5].get<double>(), M_PI / 2, 1e-6);             // capsized to starboard
}

// Loss of stability on the crest: with GZ varying along the wave (--restoring wave) this ship
// capsizes at Fn 0.3, chi_c -10 deg, H/lambda 0.05 within a minute while it keeps its course (no
// broaching: the heading stays within a few degrees); with the calm-water GZ the same run rolls
// about 18 deg and survives.
TEST(CliSimulateFourDof, GzOnTheWaveCapsizesWithoutBroaching) {
  const std::vector<std::string> run{"--fn",        "0.3",  "--heading-deg", "-10",
                                     "--steepness", "0.05", "--t-end",       "80"};
  std::vector<std::string> wave = run;
  wave.insert(wave.end(), {"--restoring", "wave"});
  const json on = four_dof_json(wave);
  const json calm = four_dof_json(run);
  EXPECT_EQ(on["results"]["outcome"], "capsize");
  EXPECT_EQ(on["forces"]["restoring"], "wave");
  EXPECT_LT(on["results"]["max_heading_deviation_deg"].get<double>(), 10.0);
  EXPECT_TRUE(on["results"]["broaching_time"].is_null());
  EXPECT_NE(calm["results"]["outcome"], "capsize");
  EXPECT_LT(calm["results"]["max_abs_roll_deg"].get<double>(), 30.0);
  std::cout << "[ 4dof CLI ] Fn 0.3, chi_c -10 deg, H/lambda 0.05: GZ on the wave: capsize at "
            << on["results"]["capsize_time"] << " s; calm-water GZ: " << calm["results"]["outcome"]
            << ", max |phi| " << calm["results"]["max_abs_roll_deg"] << " deg\n";
}

TEST(CliSimulateFourDof, CapsizeFromALargeHeelStopsAtTheEvent) {
  // Calm water, started at 80 deg heel rolling further at 0.2 rad/s: GZ of this low-GM ship
  // cannot stop it before 90 deg.
  const json j = four_dof_json({"--fn", "0.2", "--heading-deg", "0", "--steepness", "0", "--t-end",
                                "60", "--x0", "0,8.3,0,0,0,1.3963,0.2,0"});
  const json& res = j["results"];
  EXPECT_EQ(res["outcome"], "capsize");
  const double t = res["capsize_time"];
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 60.0);
  EXPECT_NEAR(std::abs(res["final_state"][5].get<double>()), M_PI / 2, 1e-6);
  EXPECT_DOUBLE_EQ(res["t_reached"].get<double>(), t);
}

TEST(CliSimulateFourDof, BadFlagsExitTwoWithoutOutput) {
  cli_test::TempDir dir("simulate-4dof-bad");
  const std::string out = (dir / "out").string();
  const std::vector<std::string> base{"simulate", "son-nomoto-container", "--model", "4dof"};
  const std::vector<std::pair<std::string, std::vector<std::string>>> cases = {
      {"--fn", {"--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.03"}},
      {"--steepness",
       {"--fn", "0.2", "--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.5"}},
      {"--heading-deg",
       {"--fn", "0.2", "--heading-deg", "200", "--lambda-over-l", "1.5", "--steepness", "0.03"}},
      {"--lambda-over-l",
       {"--fn", "0.2", "--heading-deg", "0", "--lambda-over-l", "-1", "--steepness", "0.03"}},
      {"--fn",
       {"--fn", "5", "--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.03"}},
      {"--model", {"--model", "5dof"}},
      {"--x0",
       {"--fn", "0.2", "--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.03",
        "--x0", "0,1,2"}},
      {"--set",
       {"--fn", "0.2", "--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.03",
        "--set", "fn=0.3"}},
      {"--phi-max-deg",
       {"--fn", "0.2", "--heading-deg", "0", "--lambda-over-l", "1.5", "--steepness", "0.03",
        "--phi-max-deg", "0"}},
  };
  for (const auto& [flag, extra] : cases) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    args.insert(args.end(), {"--out", out});
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.err;
    ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << flag << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(dir.entries(), 0u) << r.err;
  }
  // The A-2's file gives no roll damping: estimated (Ikeda's method), it runs; the flag's bad
  // values are errors.
  const std::vector<std::string> wave{
      "--fn", "0.3",         "--heading-deg", "-10",     "--lambda-over-l",
      "1.5",  "--steepness", "0.1",           "--t-end", "5"};
  std::vector<std::string> a2{"simulate", "a2-purse-seiner", "--model", "4dof"};
  a2.insert(a2.end(), wave.begin(), wave.end());
  const auto estimated = cli_test::run(a2);
  EXPECT_EQ(estimated.exit_code, 0) << estimated.err;
  for (const char* bad : {"x", "-0.1", "0,0", "0.1,0.2,0.3"}) {
    std::vector<std::string> args = a2;
    args.insert(args.end(), {"--roll-damping", bad});
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_EQ(r.err.rfind("capsize: error: --roll-damping", 0), 0u) << r.err;
  }
  // With extinction coefficients it runs.
  a2.insert(a2.end(), {"--roll-damping", "0.1,0.05"});
  const auto damped = cli_test::run(a2);
  EXPECT_EQ(damped.exit_code, 0) << damped.err;
  // The 4-DOF flags belong to --model 4dof only.
  const auto r = cli_test::run({"simulate", "lorenz", "--t-end", "1", "--fn", "0.2"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--fn"), std::string::npos) << r.err;
}

// The 6-DOF model in the same run: heave and pitch added (state of 12 plus the memory states),
// the heave following the wave; classified as the 4-DOF runs are.
TEST(CliSimulateSixDof, WritesSeriesWithHeaveAndPitch) {
  // The A-2 at Fn 0.3, chi_c -10 deg in steep waves (lambda/L 1.5, H/lambda 0.05): the encounter
  // period (14.5 s) is about twice the roll period, so roll grows parametrically. With the
  // heave and pitch diffraction (the default) the heave excitation is smaller (the added mass of
  // the sections in the crest's downward flow acceleration opposes the Froude-Krylov force
  // there), the hull follows the surface less, the restoring varies more along the wave, and
  // the ship capsizes within the minute, the heading kept; without it the roll stays bounded.
  cli_test::TempDir dir("simulate-6dof");
  const auto run = [&](const std::string& name, bool diffraction) {
    std::vector<std::string> args{"simulate",
                                  "a2-purse-seiner",
                                  "--model",
                                  "6dof",
                                  "--fn",
                                  "0.3",
                                  "--heading-deg",
                                  "-10",
                                  "--lambda-over-l",
                                  "1.5",
                                  "--steepness",
                                  "0.05",
                                  "--t-end",
                                  "60",
                                  "--dt",
                                  "0.5",
                                  "--out",
                                  (dir / name).string()};
    if (!diffraction) args.push_back("--no-diffraction");
    return cli_test::run(args);
  };
  const auto with = run("with", true), without = run("without", false);
  ASSERT_EQ(with.exit_code, 0) << with.err;
  ASSERT_EQ(without.exit_code, 0) << without.err;
  const json meta_with = json::parse(cli_test::read_file(dir / "with" / "metadata.json"));
  const json meta = json::parse(cli_test::read_file(dir / "without" / "metadata.json"));
  EXPECT_EQ(meta_with["results"]["outcome"], "capsize");
  EXPECT_LT(meta_with["results"]["max_heading_deviation_deg"].get<double>(), 10.0);
  EXPECT_EQ(meta_with["inputs"]["forces"]["diffraction"], true);
  const json& res = meta["results"];
  EXPECT_EQ(meta["inputs"]["model"], "six-dof");
  EXPECT_EQ(meta["inputs"]["forces"]["diffraction"], false);
  EXPECT_EQ(res["outcome"], "periodic");
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(dir / "without" / "timeseries.csv"), &header);
  EXPECT_EQ(header.rfind("t,xi_over_lambda,u,v,chi,r,phi,p,delta,z,w,theta,q,s_heave_1", 0), 0u)
      << header;
  ASSERT_EQ(rows.size(), 121u);
  const auto rows_with = parse_csv(cli_test::read_file(dir / "with" / "timeseries.csv"), &header);
  // Heave about the calm draught: G's depth oscillates with the wave (amplitude H/2 = 1.29 m at
  // lambda/L 1.5 for the 34.5 m A-2); less than the wave amplitude, more than a tenth of it.
  const auto heave_amplitude = [](const std::vector<std::vector<double>>& r, double t0, double t1) {
    double lo = 1e9, hi = -1e9;
    for (const auto& row : r)
      if (row[0] >= t0 && row[0] < t1) lo = std::min(lo, row[9]), hi = std::max(hi, row[9]);
    return 0.5 * (hi - lo);
  };
  const double amplitude = heave_amplitude(rows, 20.0, 60.0);
  const double wave_amplitude = 0.5 * 0.05 * 1.5 * 34.5;
  EXPECT_LT(amplitude, wave_amplitude);
  EXPECT_GT(amplitude, 0.1 * wave_amplitude);
  const double early = heave_amplitude(rows, 5.0, 20.0);
  const double early_with = heave_amplitude(rows_with, 5.0, 20.0);
  EXPECT_LT(early_with, early);
  std::cout << "[ 6dof CLI ] A-2 Fn 0.3, chi_c -10 deg, H/lambda 0.05: with diffraction "
            << meta_with["results"]["outcome"] << " at " << meta_with["results"]["capsize_time"]
            << " s (heave amplitude " << early_with << " m over 5-20 s); without " << res["outcome"]
            << ", heave amplitude " << early << " m, then " << amplitude << " m (wave "
            << wave_amplitude << " m), max |phi| " << res["max_abs_roll_deg"] << " deg\n";
  // A 4-DOF-sized --x0 is an error naming the flag and the 6-DOF state.
  const auto bad = cli_test::run({"simulate", "a2-purse-seiner", "--model", "6dof", "--fn", "0.3",
                                  "--heading-deg", "-10", "--lambda-over-l", "1.5", "--steepness",
                                  "0.05", "--x0", "0,8,0,0,0,0,0,0"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--x0"), std::string::npos) << bad.err;
  const auto wave = cli_test::run({"simulate", "a2-purse-seiner", "--model", "6dof", "--fn", "0.3",
                                   "--heading-deg", "-10", "--lambda-over-l", "1.5", "--steepness",
                                   "0.05", "--restoring", "wave"});
  EXPECT_EQ(wave.exit_code, 2);
  EXPECT_NE(wave.err.find("--restoring"), std::string::npos) << wave.err;
}

// Irregular sea: in waves much longer than the ship (JONSWAP T_p 10 s, lambda_p 156 m = 4.5 L
// for the 34.5 m A-2) the 6-DOF heave follows the surface at G: z - mean(z) ~ -zeta(X_G, t)
// (heave RAO -> 1 as lambda/L grows), the sea rebuilt here from the same spectrum, seed and
// number of components, X_G = xi_G + c t the earth-fixed position (four_dof.hpp).
TEST(CliSimulateSixDof, HeaveFollowsTheIrregularSurfaceInLongWaves) {
  cli_test::TempDir dir("simulate-6dof-sea");
  const fs::path out = dir / "run";
  const auto r = cli_test::run({"simulate",      "a2-purse-seiner",
                                "--model",       "6dof",
                                "--fn",          "0.3",
                                "--heading-deg", "-10",
                                "--spectrum",    "jonswap",
                                "--hs",          "2",
                                "--tp",          "10",
                                "--components",  "20",
                                "--seed",        "3",
                                "--t-end",       "150",
                                "--dt",          "0.5",
                                "--out",         out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["irregular_sea"]["components"], 20);
  EXPECT_EQ(meta["inputs"]["steepness"], 0.0);
  const double lambda = meta["inputs"]["lambda_over_l"].get<double>() * 34.5;
  const double c = meta["results"]["celerity"].get<double>();
  EXPECT_NEAR(lambda, 9.81 * 100 / (2 * 3.14159265358979), 0.5);  // the peak wavelength
  ship::IrregularWaveOptions wo;
  wo.components = 20;
  wo.seed = 3;
  const ship::LongCrestedSea sea(ship::WaveSpectrum::jonswap(2.0, 10.0), wo);
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  std::vector<double> z, minus_zeta;
  for (const auto& row : rows) {
    if (row[0] < 30.0) continue;  // the start-up transient
    z.push_back(row[9]);
    minus_zeta.push_back(-sea.elevation(row[1] * lambda + c * row[0], row[0]));
  }
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  const double mz = mean(z), me = mean(minus_zeta);
  double szz = 0, see = 0, sze = 0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    szz += (z[i] - mz) * (z[i] - mz);
    see += (minus_zeta[i] - me) * (minus_zeta[i] - me);
    sze += (z[i] - mz) * (minus_zeta[i] - me);
  }
  const double correlation = sze / std::sqrt(szz * see), ratio = std::sqrt(szz / see);
  std::cout << "[ 6dof CLI ] A-2 in JONSWAP H_s 2 m T_p 10 s: heave vs -zeta at G: correlation "
            << correlation << ", std ratio " << ratio << '\n';
  EXPECT_GT(correlation, 0.9);
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.1);
  // Sea flags without --spectrum, or with --restoring wave, are errors naming the flag.
  const auto no_spectrum = cli_test::run({"simulate", "a2-purse-seiner", "--model", "6dof", "--fn",
                                          "0.3", "--heading-deg", "-10", "--lambda-over-l", "1.5",
                                          "--steepness", "0.05", "--hs", "2"});
  EXPECT_EQ(no_spectrum.exit_code, 2);
  EXPECT_NE(no_spectrum.err.find("--hs"), std::string::npos) << no_spectrum.err;
  const auto steep =
      cli_test::run({"simulate", "a2-purse-seiner", "--model", "4dof", "--fn", "0.3",
                     "--heading-deg", "-10", "--spectrum", "jonswap", "--hs", "20", "--tp", "8"});
  EXPECT_EQ(steep.exit_code, 2);
  EXPECT_NE(steep.err.find("--hs"), std::string::npos) << steep.err;
}

// --integral-gain: the PID autopilot's integral is written as the last column; a negative gain
// is an error naming the flag.
TEST(CliSimulateFourDof, PidAutopilotWritesItsIntegral) {
  cli_test::TempDir dir("simulate-pid");
  const fs::path out = dir / "run";
  const auto r = cli_test::run({"simulate",
                                "son-nomoto-container",
                                "--model",
                                "4dof",
                                "--fn",
                                "0.2",
                                "--heading-deg",
                                "-20",
                                "--lambda-over-l",
                                "1.5",
                                "--steepness",
                                "0.03",
                                "--integral-gain",
                                "0.05",
                                "--t-end",
                                "60",
                                "--dt",
                                "1",
                                "--out",
                                out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  EXPECT_EQ(header, "t,xi_over_lambda,u,v,chi,r,phi,p,delta,chi_error_integral");
  ASSERT_EQ(rows.size(), 61u);
  // dI/dt = chi - chi_c below the rudder limit: the integral is the trapezoidal sum to O(dt^2).
  double sum = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    sum += 0.5 * (rows[i][4] + rows[i - 1][4] - 2.0 * (-20.0 * 3.14159265358979 / 180.0));
  const double deviation = json::parse(
      cli_test::read_file(out / "metadata.json"))["results"]["max_heading_deviation_deg"];
  EXPECT_NEAR(rows.back()[9], sum, 0.02 * (std::abs(sum) + deviation * 60.0 / 57.3));
  const auto bad = cli_test::run({"simulate", "son-nomoto-container", "--model", "4dof", "--fn",
                                  "0.2", "--heading-deg", "-20", "--lambda-over-l", "1.5",
                                  "--steepness", "0.03", "--integral-gain", "-1"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--integral-gain"), std::string::npos) << bad.err;
}

namespace {

// --fixed-yaw (seed 000's "yaw fixed"): the heading, yaw rate and rudder columns stay at their
// start values while the ship sways and rolls; never broaching; recorded in metadata.json. A
// start with a yaw rate, or the flag without --model, is an error naming the flag.
TEST(CliSimulateFourDof, FixedYawHoldsTheHeading) {
  cli_test::TempDir dir("simulate-fixed-yaw");
  for (const char* kind : {"4dof", "6dof"}) {
    const bool six = std::string(kind) == "6dof";
    const fs::path out = dir / kind;
    const auto r = cli_test::run(
        {"simulate", six ? "a2-purse-seiner" : "son-nomoto-container", "--model", kind, "--fn",
         six ? "0.3" : "0.2", "--heading-deg", "-30", "--lambda-over-l", "1.5", "--steepness",
         "0.04", "--fixed-yaw", "--t-end", six ? "30" : "60", "--dt", "1", "--out", out.string()});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.out.find("yaw fixed"), std::string::npos) << r.out;
    std::string header;
    const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
    ASSERT_EQ(rows.size(), six ? 31u : 61u);
    EXPECT_EQ(header.rfind("t,xi_over_lambda,u,v,chi,r,phi,p,delta", 0), 0u) << header;
    double max_sway = 0.0, max_roll = 0.0;
    for (const auto& row : rows) {
      EXPECT_EQ(row[4], rows.front()[4]) << kind << " t " << row[0];  // chi
      EXPECT_EQ(row[5], 0.0) << kind << " t " << row[0];              // r
      EXPECT_EQ(row[8], 0.0) << kind << " t " << row[0];              // delta
      max_sway = std::max(max_sway, std::abs(row[3]));
      max_roll = std::max(max_roll, std::abs(row[6]));
    }
    EXPECT_NEAR(rows.front()[4], -30.0 * 3.14159265358979 / 180.0, 1e-12);
    const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
    EXPECT_EQ(meta["inputs"]["yaw_fixed"], true);
    EXPECT_EQ(meta["results"]["max_heading_deviation_deg"].get<double>(), 0.0);
    EXPECT_NE(meta["results"]["outcome"], "broaching");
    EXPECT_TRUE(meta["results"]["broaching_time"].is_null());
    std::cout << "[ " << kind << " CLI ] yaw fixed at chi_c = -30 deg: " << r.out << "  max |v| "
              << max_sway << " m/s, max |phi| " << max_roll * 57.29578 << " deg, chi constant over "
              << rows.size() << " samples\n";
    EXPECT_GT(max_sway, 1e-3);  // the other modes are free
  }
  const auto turning =
      cli_test::run({"simulate", "son-nomoto-container", "--model", "4dof", "--fn", "0.2",
                     "--heading-deg", "-30", "--lambda-over-l", "1.5", "--steepness", "0.03",
                     "--fixed-yaw", "--x0", "0.5,5,0,-0.5,0.01,0,0,0"});
  EXPECT_EQ(turning.exit_code, 2);
  EXPECT_NE(turning.err.find("--x0"), std::string::npos) << turning.err;
  const auto no_model = cli_test::run(
      {"simulate", "cusp", "--set", "mu=0", "--x0", "1", "--t-end", "1", "--fixed-yaw"});
  EXPECT_EQ(no_model.exit_code, 2);
  EXPECT_NE(no_model.err.find("--fixed-yaw"), std::string::npos) << no_model.err;
}

// --fixed-rudder (seed 000's following-sea runs): the rudder stays at 0 while the quartering
// wave turns the free ship, which the autopilot would otherwise correct.
TEST(CliSimulateFourDof, FixedRudderLeavesTheYawFree) {
  cli_test::TempDir dir("simulate-fixed-rudder");
  const fs::path out = dir / "out";
  const auto r =
      cli_test::run({"simulate", "son-nomoto-container", "--model", "4dof", "--fn", "0.2",
                     "--heading-deg", "-30", "--lambda-over-l", "1.5", "--steepness", "0.04",
                     "--fixed-rudder", "--t-end", "60", "--dt", "1", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("rudder fixed"), std::string::npos) << r.out;
  std::string header;
  const auto rows = parse_csv(cli_test::read_file(out / "timeseries.csv"), &header);
  ASSERT_EQ(rows.size(), 61u);
  double max_yaw_rate = 0.0;
  for (const auto& row : rows) {
    EXPECT_EQ(row[8], 0.0) << "t " << row[0];  // delta
    max_yaw_rate = std::max(max_yaw_rate, std::abs(row[5]));
  }
  EXPECT_GT(max_yaw_rate, 1e-4);  // the yaw is free
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["rudder_held"], true);
  EXPECT_EQ(meta["inputs"]["yaw_fixed"], false);
  const auto both = cli_test::run({"simulate", "son-nomoto-container", "--model", "4dof", "--fn",
                                   "0.2", "--heading-deg", "-30", "--lambda-over-l", "1.5",
                                   "--steepness", "0.04", "--fixed-rudder", "--fixed-yaw"});
  EXPECT_EQ(both.exit_code, 2);
  EXPECT_NE(both.err.find("--fixed-rudder"), std::string::npos) << both.err;
}

}  // namespace
