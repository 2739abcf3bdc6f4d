// `capsize broaching` and `capsize chart` as users run them on the A-2 in seed 002's wave:
// the threshold with its bracket (--json), the manifolds below and above it (--out), the chart
// by continuation and by simulation agreeing to the grid's resolution, and bad input (exit 2,
// one line, nothing written).
#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace {

using nlohmann::json;

const std::vector<std::string> kWave{"--lambda-over-l", "1.5", "--steepness", "0.108695652"};

std::vector<std::string> with(std::vector<std::string> args, const std::vector<std::string>& more) {
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(CliBroaching, ThresholdWithBracketAndManifolds) {
  const auto base = with(with({"broaching", "a2-purse-seiner"}, kWave), {"--heading-deg", "-10"});
  const auto r = cli_test::run(with(base, {"--json"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out)["results"];
  const double fn = j["fn_cr"], lo = j["bracket"][0], hi = j["bracket"][1];
  EXPECT_TRUE(j["bvp"].get<bool>());
  EXPECT_LT(hi - lo, 1e-8);
  EXPECT_GE(fn, lo - 1e-6);
  EXPECT_LE(fn, hi + 1e-6);
  EXPECT_EQ(j["fate_below"].get<std::string>().rfind("overtaken", 0), 0u);
  EXPECT_EQ(j["fate_above"].get<std::string>().rfind("captured", 0), 0u);

  cli_test::TempDir dir("broaching");
  const auto w = cli_test::run(with(base, {"--out", (dir / "b").string(), "--manifolds"}));
  ASSERT_EQ(w.exit_code, 0) << w.err;
  for (const char* f :
       {"metadata.json", "connecting_orbit.csv", "manifold_below.csv", "manifold_above.csv"})
    EXPECT_TRUE(std::filesystem::exists(dir / "b" / f)) << f;
  const json meta = json::parse(cli_test::read_file(dir / "b" / "metadata.json"));
  EXPECT_EQ(meta["manifolds"]["above"]["fate"], "capsize");
  EXPECT_EQ(meta["manifolds"]["below"]["fate"], "overtaken: periodic motion");
  EXPECT_NE(w.out.find("broaching threshold Fn_cr"), std::string::npos) << w.out;
}

TEST(CliBroaching, BadInputIsOneLineAndWritesNothing) {
  cli_test::TempDir dir("broaching-bad");
  const std::string out = (dir / "x").string();
  const auto wave = with({"broaching", "a2-purse-seiner"}, kWave);
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {with(wave, {"--heading-deg", "95"}), "--heading-deg"},
      {with({"broaching", "a2-purse-seiner", "--lambda-over-l", "1.5", "--steepness", "0.2",
             "--heading-deg", "0"},
            {}),
       "--steepness"},
      {with(wave, {"--heading-deg", "0", "--manifolds"}), "--manifolds"},
      {with({"broaching", "no-such-ship"}, with(kWave, {"--heading-deg", "0"})), "no-such-ship"},
      {with({"chart", "a2-purse-seiner"},
            with(kWave, {"--heading-deg", "-95:0:5", "--fn", "0.2:0.3:0.05", "--out", out})),
       "--heading-deg"},
      {with({"chart", "a2-purse-seiner"},
            with(kWave, {"--heading-deg", "0", "--fn", "0:0.3:0.05", "--out", out})),
       "--fn"},
      {with({"chart", "a2-purse-seiner"},
            with(kWave, {"--heading-deg", "0", "--fn", "0.2", "--method", "x", "--out", out})),
       "--method"},
      {with({"chart", "a2-purse-seiner"}, with(kWave, {"--heading-deg", "0", "--fn", "0.2"})),
       "--out"},
      {with(wave, {"--heading-deg", "0", "--restoring", "x"}), "--restoring"},
      {with({"broaching", "a2-purse-seiner", "--lambda-over-l", "1.5", "--steepness",
             "0.05:0.07:0.01", "--heading-deg", "0", "--restoring", "wave"},
            {}),
       "--restoring"},
      {{"simulate", "cusp", "--t-end", "1", "--wave-lift"}, "--wave-lift"},
      {{"bifurcation", "a2-purse-seiner", "--model", "5dof", "--param", "wave-height", "--from",
        "3", "--to", "5", "--fn", "0.28", "--lambda-over-l", "1.5", "--out", out},
       "--model"},
      {{"bifurcation", "a2-purse-seiner", "--model", "6dof", "--param", "wave-height", "--from",
        "3", "--to", "5", "--fn", "0.28", "--lambda-over-l", "1.5", "--restoring", "wave", "--out",
        out},
       "--restoring"},
      {{"bifurcation", "a2-purse-seiner", "--model", "4dof", "--param", "draught", "--from", "3",
        "--to", "5", "--fn", "0.28", "--lambda-over-l", "1.5", "--out", out},
       "--param"},
      {{"bifurcation", "a2-purse-seiner", "--model", "4dof", "--param", "wave-height", "--from",
        "3", "--to", "9", "--fn", "0.28", "--lambda-over-l", "1.5", "--out", out},
       "--to"},
      {{"bifurcation", "a2-purse-seiner", "--model", "4dof", "--param", "heading", "--from", "0",
        "--to", "-10", "--fn", "0.28", "--lambda-over-l", "1.5", "--out", out},
       "--steepness"},
  };
  for (const auto& [args, key] : cases) {
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << key << ": " << r.err;
    EXPECT_EQ(r.err.rfind("capsize: error:", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_EQ(dir.entries(), 0u);
}

// The optional forces of the model (--wave-lift, --restoring wave) reach the model and the
// metadata: the slender-body lift moves the threshold at chi_c = -10 deg a little (not at
// chi_c = 0, where it vanishes); GZ on the wave where the crest overtops the A-2's deck (H 5.6 m,
// depth 3.07 m) is a solver failure (exit 3) that says where.
TEST(CliBroaching, OptionalForcesOfTheModel) {
  const auto base = with(with({"broaching", "a2-purse-seiner"}, kWave), {"--json"});
  const auto plain = cli_test::run(with(base, {"--heading-deg", "-10"}));
  const auto lift = cli_test::run(with(base, {"--heading-deg", "-10", "--wave-lift"}));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  ASSERT_EQ(lift.exit_code, 0) << lift.err;
  const json p = json::parse(plain.out), l = json::parse(lift.out);
  EXPECT_EQ(l["inputs"]["forces"]["wave_particle_lift"], true);
  EXPECT_EQ(p["inputs"]["forces"]["wave_particle_lift"], false);
  const double fn_plain = p["results"]["fn_cr"], fn_lift = l["results"]["fn_cr"];
  std::cout << "[ CLI broaching ] chi_c -10 deg: Fn_cr " << fn_plain << ", with the wave lift "
            << fn_lift << "\n";
  EXPECT_GT(std::abs(fn_lift - fn_plain), 1e-5);
  EXPECT_LT(std::abs(fn_lift - fn_plain), 1e-2);
  const auto zero = cli_test::run(with(base, {"--heading-deg", "0", "--wave-lift"}));
  const auto zero_plain = cli_test::run(with(base, {"--heading-deg", "0"}));
  ASSERT_EQ(zero.exit_code, 0) << zero.err;
  // The same connection (in the symmetric subspace the lift vanishes; its chi-derivative
  // changes only the Newton iterations' Jacobian, not the solution).
  EXPECT_NEAR(json::parse(zero.out)["results"]["fn_cr"].get<double>(),
              json::parse(zero_plain.out)["results"]["fn_cr"].get<double>(), 1e-12);

  const auto steep = cli_test::run(with(base, {"--heading-deg", "-10", "--restoring", "wave"}));
  EXPECT_EQ(steep.exit_code, 3) << steep.err;
  EXPECT_NE(steep.err.find("GZ on the wave"), std::string::npos) << steep.err;
  EXPECT_NE(steep.err.find("xi_G/lambda"), std::string::npos) << steep.err;
}

// The chart by continuation and by time-domain runs: the first captured grid Fn of the runs
// lies within one grid step above the continued threshold at every heading.
TEST(CliChart, ContinuationAndSimulationAgreeToTheGrid) {
  cli_test::TempDir dir("chart");
  const auto r =
      cli_test::run(with(with({"chart", "a2-purse-seiner"}, kWave),
                         {"--heading-deg", "-10:10:10", "--fn", "0.28:0.34:0.01", "--method",
                          "both", "--threads", "2", "--out", (dir / "c").string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json meta = json::parse(cli_test::read_file(dir / "c" / "metadata.json"));
  const json& cmp = meta["results"]["comparison"];
  EXPECT_EQ(cmp["headings_compared"], 3);
  EXPECT_EQ(cmp["within_one_fn_step"], 3) << cmp.dump();
  for (const char* f : {"curves.csv", "regions.csv", "regions_simulation.csv",
                        "stability_changes.csv", "metadata.json"})
    EXPECT_TRUE(std::filesystem::exists(dir / "c" / f)) << f;
  const std::string regions = cli_test::read_file(dir / "c" / "regions.csv");
  EXPECT_EQ(std::count(regions.begin(), regions.end(), '\n'), 1 + 3 * 7);
  // Mirror symmetry of the continued threshold.
  const json& columns = meta["columns"];
  EXPECT_NEAR(columns[0]["fn_broaching"].get<double>(), columns[2]["fn_broaching"].get<double>(),
              1e-9);
}

}  // namespace

// --certificate-radius R: the continued BVP at chi_c = -10 deg certified by the two manifolds at
// Fn_cr +- R (the bracket 2R wide, containing the threshold of the default 1e-9 bracket).
TEST(CliBroaching, CertificateRadius) {
  const auto base = with(with({"broaching", "a2-purse-seiner"}, kWave), {"--heading-deg", "-10"});
  const auto r = cli_test::run(with(base, {"--json", "--certificate-radius", "1e-7"}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out)["results"];
  const double fn = j["fn_cr"], lo = j["bracket"][0], hi = j["bracket"][1];
  EXPECT_TRUE(j["bvp"].get<bool>());
  EXPECT_NEAR(hi - lo, 2e-7, 1e-12);
  EXPECT_NEAR(0.5 * (lo + hi), fn, 1e-12);
  // The default bracket (1e-9 wide) lies inside.
  const json d = json::parse(cli_test::run(with(base, {"--json"})).out)["results"];
  EXPECT_GE(d["bracket"][0].get<double>(), lo);
  EXPECT_LE(d["bracket"][1].get<double>(), hi);
  EXPECT_LT(j["manifolds"].get<int>(), d["manifolds"].get<int>());
  for (const char* bad : {"0", "-1e-7", "1e-6", "x"}) {
    const auto e = cli_test::run(with(base, {"--certificate-radius", bad}));
    EXPECT_EQ(e.exit_code, 2) << bad;
    EXPECT_NE(e.err.find("--certificate-radius"), std::string::npos) << e.err;
  }
}

// The 6-DOF model's overtaken motion (--model 6dof): started from the 4-DOF orbit lifted and
// corrected by collocation in the whole state. In following seas at a low wave the surge and
// position are those of the 4-DOF orbit (the period to 1e-3 relative), and the vertical modes
// and memory add only multipliers inside the unit circle.
TEST(CliBifurcation, SixDofOvertakenMotion) {
  cli_test::TempDir dir("bifurcation-6dof");
  const std::vector<std::string> base{"bifurcation",
                                      "a2-purse-seiner",
                                      "--param",
                                      "wave-height",
                                      "--from",
                                      "1.0",
                                      "--to",
                                      "2.0",
                                      "--fn",
                                      "0.25",
                                      "--lambda-over-l",
                                      "1.5",
                                      "--max-orbits",
                                      "2",
                                      "--json"};
  const auto six = cli_test::run(with(with(base, {"--model", "6dof"}), {}));
  ASSERT_EQ(six.exit_code, 0) << six.err;
  const auto four = cli_test::run(with(with(base, {"--model", "4dof"}), {}));
  ASSERT_EQ(four.exit_code, 0) << four.err;
  const json s = json::parse(six.out)["results"], f = json::parse(four.out)["results"];
  EXPECT_EQ(s["start"].get<std::string>().rfind("the 4-DOF orbit", 0), 0u) << s["start"];
  const double t6 = s["families"][0]["period_start"], t4 = f["families"][0]["period_start"];
  std::cout << "[ 6dof bifurcation ] H = 1 m, Fn 0.25: period " << t6 << " s (4-DOF " << t4
            << " s)\n";
  EXPECT_NEAR(t6 / t4, 1.0, 1e-3);
  EXPECT_EQ(s["families"][0]["unstable_start"].get<int>(), 0);
}
