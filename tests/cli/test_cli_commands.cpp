// The commands as users run them: results checked against closed forms or the library, output
// directories complete (CSV, JSON metadata, PNG when matplotlib is there), stderr quiet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analyses/surf_riding/melnikov.hpp"
#include "cli_runner.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship/forces/froude_krylov_surge.hpp"
#include "ship/propulsion/calm_water_speed.hpp"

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

std::size_t csv_rows(const fs::path& file) {
  std::istringstream in(cli_test::read_file(file));
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

std::string csv_header(const fs::path& file) {
  std::istringstream in(cli_test::read_file(file));
  std::string line;
  std::getline(in, line);
  return line;
}

TEST(CliModels, ListsTestbedAndShipModels) {
  const json j = run_json({"models", "--json"});
  std::vector<std::string> names;
  for (const auto& m : j["testbed_models"]) names.push_back(m["name"]);
  for (const char* n : {"cusp", "ab", "lorenz", "brusselator", "bratu"})
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  ASSERT_EQ(j["ship_models"].size(), 3u);
  EXPECT_EQ(j["ship_models"][2]["name"], "six-dof");
  const auto& four = j["ship_models"][1];
  EXPECT_EQ(four["name"], "surge-sway-yaw-roll");
  EXPECT_EQ(four["state"], json({"xi_over_lambda", "u", "v", "chi", "r", "phi", "p", "delta"}));
  const auto& surge = j["ship_models"][0];
  EXPECT_EQ(surge["name"], "surge-1dof");
  EXPECT_EQ(surge["state"], json({"xi_over_lambda", "u"}));
  std::vector<std::string> parameters;
  for (const auto& p : surge["parameters"]) parameters.push_back(p["name"]);
  EXPECT_EQ(parameters, (std::vector<std::string>{"fn", "lambda_over_l", "steepness"}));
  const auto text = cli_test::run({"models"});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("surge-1dof"), std::string::npos);
}

TEST(CliContinue, CuspFoldsAtTheClosedForm) {
  // x' = mu + lambda x - x^3: folds where 3x^2 = lambda, mu = -+2 (lambda/3)^(3/2).
  for (double lambda : {1.0, 2.5}) {
    const json j = run_json({"continue", "cusp", "--param", "mu", "--from", "-3", "--to", "3",
                             "--set", "lambda=" + std::to_string(lambda), "--json"});
    const double mu_fold = 2.0 * std::pow(lambda / 3.0, 1.5);
    int folds = 0;
    for (const auto& sp : j["branch"]["special_points"]) {
      if (sp["type"] != "fold") continue;
      ++folds;
      const double mu = sp["parameters"]["mu"], x = sp["state"]["x"];
      EXPECT_NEAR(std::abs(mu), mu_fold, 1e-8 * mu_fold);
      EXPECT_NEAR(x * x, lambda / 3.0, 1e-8);
      EXPECT_NEAR(sp["parameters"]["lambda"].get<double>(), lambda, 0.0);
    }
    EXPECT_EQ(folds, 2);
  }
}

TEST(CliContinue, OutWritesBranchSpecialPointsMetadataAndDiagram) {
  cli_test::TempDir dir("continue");
  const fs::path out = dir / "lorenz";
  const auto r = cli_test::run(
      {"continue", "lorenz", "--param", "rho", "--from", "0", "--to", "30", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_EQ(csv_header(out / "branch.csv"),
            "arclength,sigma,rho,beta,x,y,z,n_unstable,stable,type");
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["generator"], "capsize");
  EXPECT_EQ(meta["command"], "continue");
  EXPECT_FALSE(meta["version"].get<std::string>().empty());
  EXPECT_EQ(meta["arguments"][1], "lorenz");
  EXPECT_GT(meta["timings_s"]["continuation"].get<double>(), 0.0);
  EXPECT_GT(meta["settings"]["newton_residual_tolerance"].get<double>(), 0.0);
  EXPECT_EQ(csv_rows(out / "branch.csv"), 1u + meta["branch"]["points"].get<std::size_t>());
  // The pitchfork at rho = 1 is on this branch (x = y = z = 0).
  bool pitchfork = false;
  for (const auto& sp : meta["branch"]["special_points"])
    if (sp["type"] == "branch point")
      pitchfork = pitchfork || std::abs(sp["parameters"]["rho"].get<double>() - 1.0) < 1e-8;
  EXPECT_TRUE(pitchfork);
  EXPECT_GT(csv_rows(out / "special_points.csv"), 1u);
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "bifurcation_diagram.png"));
  }
  EXPECT_EQ(dir.entries(), 1u);  // no staging directory left next to it

  // Running again replaces the previous output.
  const auto again = cli_test::run(
      {"continue", "lorenz", "--param", "rho", "--from", "0", "--to", "2", "--out", out.string()});
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const json meta2 = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta2["inputs"]["to"], 2.0);
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(CliContinue, SurgeModelFoldIsTheExistenceBoundary) {
  const ship::Ship s = ship::load_ship("a2-purse-seiner");
  const auto wave = ship::RegularWave::from_ratios(s.length(), 2.0, 0.03);
  const double c = wave.celerity(), f = ship::surge_force_amplitude(s, wave);
  const auto tp = s.propeller().thrust_polynomial(s.water_density());
  // n with T(c; n) = R(c) - f: the positive root of tau0 n^2 + tau1 c n + tau2 c^2 - R(c) + f.
  const double qa = tp.tau0, qb = tp.tau1 * c, qc = tp.tau2 * c * c - s.resistance()(c) + f;
  const double n = (-qb + std::sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
  const double fn = ship::nominal_froude_number(s, n);
  const json j =
      run_json({"continue", "surge-1dof", "--ship", "a2-purse-seiner", "--from", "0.56", "--to",
                "0.3", "--set", "lambda_over_l=2", "--set", "steepness=0.03", "--json"});
  EXPECT_EQ(j["ship"], "a2-purse-seiner");
  int folds = 0;
  for (const auto& sp : j["branch"]["special_points"])
    if (sp["type"] == "fold") {
      ++folds;
      EXPECT_NEAR(sp["parameters"]["fn"].get<double>(), fn, 1e-8 * fn);
      EXPECT_NEAR(sp["state"]["xi_over_lambda"].get<double>(), -0.25, 1e-8);
    }
  EXPECT_EQ(folds, 1);
  // Below the fold there is no surf-riding equilibrium to start from: bad input, with the range.
  const auto r =
      cli_test::run({"continue", "surge-1dof", "--ship", "a2-purse-seiner", "--from", "0.2", "--to",
                     "0.3", "--set", "lambda_over_l=2", "--set", "steepness=0.03"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("they exist for"), std::string::npos) << r.err;
}

// The 4-DOF model through the generic `continue`: at chi_c = 0 its surf-riding fold in fn is
// Surge1Dof's (the lateral states vanish), whose closed form the test above checks.
TEST(CliContinue, FourDofSurfRidingFoldIsSurge1Dofs) {
  const auto fold_of = [](const json& j) {
    std::vector<double> fns;
    for (const auto& sp : j["branch"]["special_points"])
      if (sp["type"] == "fold") fns.push_back(sp["parameters"]["fn"].get<double>());
    return fns;
  };
  const auto four =
      fold_of(run_json({"continue", "surge-sway-yaw-roll", "--ship", "a2-purse-seiner", "--from",
                        "0.4", "--to", "0.1", "--set", "steepness=0.03", "--json"}));
  const auto surge = fold_of(
      run_json({"continue", "surge-1dof", "--ship", "a2-purse-seiner", "--from", "0.4", "--to",
                "0.1", "--set", "steepness=0.03", "--set", "lambda_over_l=1.5", "--json"}));
  // The 6-DOF model's too: heave and trim follow the wave quasi-statically at an equilibrium.
  const auto six = fold_of(run_json({"continue", "six-dof", "--ship", "a2-purse-seiner", "--from",
                                     "0.4", "--to", "0.1", "--set", "steepness=0.03", "--json"}));
  ASSERT_EQ(four.size(), 1u);
  ASSERT_EQ(surge.size(), 1u);
  ASSERT_EQ(six.size(), 1u);
  EXPECT_NEAR(four[0], surge[0], 1e-10);
  EXPECT_NEAR(six[0], surge[0], 1e-10);
  // Below the fold: bad input, with the range of the surge balance.
  const auto r = cli_test::run({"continue", "surge-sway-yaw-roll", "--ship", "a2-purse-seiner",
                                "--from", "0.2", "--to", "0.3", "--set", "steepness=0.03"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("the surge balance has them for"), std::string::npos) << r.err;
}

TEST(CliShip, CheckPrintsProvenance) {
  for (const char* name : {"a2-purse-seiner", "box-barge"}) {
    const auto r = cli_test::run({"ship", "check", name, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json j = json::parse(r.out);
    // The A-2's Holtrop-Mennen fit (degree 8 to Fn 0.7, chosen in its file) misses 5 %: one
    // warning on stderr and in the JSON; the box barge's given polynomial has none.
    const bool fitted = std::string(name) == "a2-purse-seiner";
    EXPECT_EQ(r.err_lines().size(), fitted ? 1u : 0u) << r.err;
    EXPECT_EQ(j["warnings"].size(), fitted ? 1u : 0u);
    if (fitted) {
      EXPECT_EQ(r.err.rfind("capsize: warning: builtin:a2-purse-seiner: "
                            "resistance.fit_max_relative_error: ",
                            0),
                0u)
          << r.err;
    }
    EXPECT_EQ(j["name"], name);
    EXPECT_EQ(j["valid"], true);
    std::set<std::string> provenances;
    for (const auto& c : j["coefficients"]) provenances.insert(c["provenance"]);
    EXPECT_TRUE(provenances.count("given"));
    EXPECT_GT(j["derived"]["virtual_mass_surge"].get<double>(), j["mass"].get<double>());
    const auto text = cli_test::run({"ship", "check", name});
    EXPECT_EQ(text.exit_code, 0);
    EXPECT_NE(text.out.find("provenance"), std::string::npos);
    EXPECT_NE(text.out.find("particulars.length_bp"), std::string::npos);
  }
}

TEST(CliSurfRiding, MelnikovJsonIsTheLibraryValue) {
  const json j = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                           "--steepness", "0.1087", "--method", "melnikov", "--json"});
  for (const char* key :
       {"fn_cr", "n_cr", "u_cr", "celerity", "surge_force_amplitude", "lambda_over_l", "steepness"})
    EXPECT_TRUE(j.contains(key)) << key;
  const ship::Ship s = ship::load_ship("a2-purse-seiner");
  const auto t = analyses::melnikov_surf_riding_threshold(
      s, ship::RegularWave::from_ratios(s.length(), 1.5, 0.1087));
  EXPECT_EQ(j["fn_cr"].get<double>(), t.fn_cr);  // JSON keeps every digit
  EXPECT_EQ(j["n_cr"].get<double>(), t.n_cr);
  EXPECT_EQ(j["lambda_over_l"], 1.5);
  EXPECT_EQ(j["steepness"], 0.1087);
  EXPECT_NEAR(j["celerity"].get<double>(), std::sqrt(ship::kGravity * 1.5 * 34.5 / (2 * M_PI)),
              1e-12);
  // Text mode names the threshold.
  const auto text =
      cli_test::run({"surf-riding", "box-barge", "--lambda-over-l", "1.5", "--steepness", "0.05"});
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("Fn_cr"), std::string::npos);
}

TEST(CliSurfRiding, SgiscGridToDirectory) {
  cli_test::TempDir dir("grid");
  const fs::path out = dir / "out";
  const auto r = cli_test::run({"surf-riding", "a2-purse-seiner", "--lambda-over-l",
                                "1.0:3.0:0.025", "--steepness", "0.03:0.15:0.0012", "--method",
                                "melnikov", "--out", out.string() + "/"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The only stderr line: the SGISC grid's last six steepness values are beyond breaking.
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("6 of 101"), std::string::npos) << r.err;
  EXPECT_EQ(csv_rows(out / "surf_riding_threshold.csv"), 1u + 81u * 101u);
  EXPECT_EQ(csv_header(out / "surf_riding_threshold.csv"),
            "lambda_over_l,steepness,celerity,surge_force_amplitude,orbit_amplitude,n_cr,u_cr,"
            "fn_cr,breaking");
  const json meta = json::parse(cli_test::read_file(out / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["cases"], 8181);
  EXPECT_EQ(meta["results"]["failures"], 0);
  EXPECT_LT(meta["results"]["fn_cr_min"].get<double>(), meta["results"]["fn_cr_max"].get<double>());
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "surf_riding_threshold.png"));
    EXPECT_GT(fs::file_size(out / "surf_riding_threshold.png"), 10'000u);
  }
  EXPECT_EQ(dir.entries(), 1u);
}

TEST(CliSurfRiding, GridJsonHasNestedArrays) {
  const json j = run_json({"surf-riding", "box-barge", "--lambda-over-l", "1.2:2.0:0.4",
                           "--steepness", "0.04:0.08:0.02", "--json"});
  ASSERT_EQ(j["lambda_over_l"].size(), 3u);
  ASSERT_EQ(j["steepness"].size(), 3u);
  ASSERT_EQ(j["fn_cr"].size(), 3u);
  EXPECT_EQ(j["fn_cr"][0].size(), 3u);
  EXPECT_LT(j["fn_cr"][1][2].get<double>(), j["fn_cr"][1][0].get<double>());
}

TEST(CliSurfRiding, ExistenceFoldAgainstClosedForm) {
  cli_test::TempDir dir("existence");
  const fs::path out = dir / "fold";
  const auto r =
      cli_test::run({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "2", "--steepness",
                     "0.03", "--method", "existence", "--json", "--out", out.string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["fold_exists"], true);
  EXPECT_NEAR(j["fn_existence"].get<double>(), j["fn_existence_closed_form"].get<double>(),
              1e-8 * j["fn_existence_closed_form"].get<double>());
  EXPECT_LT(j["fn_existence"].get<double>(), 0.5641895835477564);  // below Fn_c = sqrt(2/(2 pi))
  EXPECT_GT(csv_rows(out / "branch.csv"), 10u);
  EXPECT_NE(cli_test::read_file(out / "special_points.csv").find("fold"), std::string::npos);
  if (have_matplotlib()) {
    EXPECT_TRUE(fs::exists(out / "surf_riding_equilibria.png"));
  }
  // A steep wave holds this ship without thrust: no fold, said so, not an error.
  const json none = run_json({"surf-riding", "a2-purse-seiner", "--lambda-over-l", "1.5",
                              "--steepness", "0.1087", "--method", "existence", "--json"});
  EXPECT_EQ(none["fold_exists"], false);
  EXPECT_TRUE(none["fn_existence"].is_null());
}

}  // namespace
