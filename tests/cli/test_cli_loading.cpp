// Loading a ship at another KG from the command line (--kg / --gm, every ship command), and the
// limiting KG that `ship hydrostatics` reports: loaded there, the ship just meets the criteria
// and its limiting KG does not move.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "cli_runner.hpp"

namespace {

using nlohmann::json;

json hydrostatics(std::vector<std::string> extra) {
  std::vector<std::string> args{
      "ship", "hydrostatics", "kreuzer-wendt-ship-c", "--heel-max-deg", "60", "--heel-step-deg",
      "5",    "--json"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = cli_test::run(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

TEST(CliLoading, TheLimitingKgIsAFixedPointOfLoadingThere) {
  const json base = hydrostatics({});
  for (const char* criteria : {"general", "container_ship"}) {
    const auto& c = base["intact_stability"][criteria];
    ASSERT_TRUE(c["met"].get<bool>()) << criteria;  // ship C as built (GM 1.0 m) meets both
    const double limit = c["limiting_kg"].get<double>();
    // 1 mm below and above the limit: met, then not met.
    for (const double dkg : {-1e-3, 1e-3}) {
      char kg[32];
      std::snprintf(kg, sizeof kg, "%.6f", limit + dkg);
      const json at = hydrostatics({"--kg", kg});
      EXPECT_NEAR(at["kg"].get<double>(), limit + dkg, 1e-6);
      EXPECT_FALSE(at["kg_from_gm"].get<bool>());
      EXPECT_NEAR(at["gz"]["calm"]["gm"].get<double>(), c["limiting_gm"].get<double>() - dkg, 2e-4);
      EXPECT_EQ(at["intact_stability"][criteria]["met"].get<bool>(), dkg < 0) << criteria;
      EXPECT_NEAR(at["intact_stability"][criteria]["limiting_kg"].get<double>(), limit, 1e-4)
          << criteria;
    }
  }
  // --gm sets KG = KM - GM.
  const json by_gm = hydrostatics({"--gm", "0.5"});
  EXPECT_NEAR(by_gm["gz"]["calm"]["gm"].get<double>(), 0.5, 1e-4);
  EXPECT_NEAR(by_gm["kg"].get<double>(), base["equilibrium"]["km"].get<double>() - 0.5, 1e-3);
}

TEST(CliLoading, BadLoadingFlagsExit2WithOneLine) {
  cli_test::TempDir dir("loading");
  const std::string out = (dir / "out").string();
  for (const auto& args : std::vector<std::vector<std::string>>{
           {"ship", "hydrostatics", "kreuzer-wendt-ship-c", "--kg", "11", "--gm", "0.5"},
           {"ship", "hydrostatics", "kreuzer-wendt-ship-c", "--gm", "-1"},
           {"ship", "hydrostatics", "kreuzer-wendt-ship-c", "--kg", "abc"},
           {"ship", "hydrostatics", "kreuzer-wendt-ship-c", "--gm", "30", "--out", out},
           {"sweep", "kreuzer-wendt-ship-c", "--model", "4dof", "--fn", "0.27", "--heights",
            "1:2:1", "--lambda-over-l", "1", "--kg", "0", "--out", out}}) {
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << args[2] << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_TRUE(r.err.find("--kg") != std::string::npos ||
                r.err.find("--gm") != std::string::npos ||
                r.err.find("particulars.gm") != std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
