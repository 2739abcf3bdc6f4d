// capsize sweep through the real program: bad flags exit 2 with one line naming the flag, a
// small run writes its CSV, JSON and summary, and a checkpoint resumes it (after kill -9 too).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "interrupted_run.hpp"

namespace {

struct BadSweep {
  std::string name;
  std::vector<std::string> extra;  // after the valid base arguments
  std::string flag;                // must appear in the error line
};

void PrintTo(const BadSweep& c, std::ostream* os) {
  *os << c.name;
}

class CliSweepBadFlags : public ::testing::TestWithParam<BadSweep> {};

TEST_P(CliSweepBadFlags, ExitTwoWithOneLineNamingTheFlag) {
  const BadSweep& c = GetParam();
  std::vector<std::string> args = {"sweep", "kreuzer-wendt-ship-c", "--model", "4dof", "--fn",
                                   "0.2776"};
  args.insert(args.end(), c.extra.begin(), c.extra.end());
  const auto r = cli_test::run(args);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = r.err_lines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_EQ(lines[0].rfind("capsize: error: ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(c.flag), std::string::npos) << lines[0];
  EXPECT_TRUE(r.out.empty()) << r.out;
}

INSTANTIATE_TEST_SUITE_P(
    Sweep, CliSweepBadFlags,
    ::testing::Values(
        BadSweep{"no_wave_law", {"--heights", "1:3:1"}, "--period-law"},
        BadSweep{"both_wave_laws",
                 {"--heights", "1:3:1", "--period-law", "4.6,0.7,1", "--lambda-over-l", "1"},
                 "--period-law"},
        BadSweep{"period_law_two_numbers",
                 {"--heights", "1:3:1", "--period-law", "4.6,0.7"},
                 "--period-law"},
        BadSweep{"negative_height", {"--heights", "-1", "--lambda-over-l", "1"}, "--heights"},
        BadSweep{"breaking_wave", {"--heights", "30", "--lambda-over-l", "1"}, "--heights"},
        BadSweep{"bad_range", {"--heights", "3:1:1", "--lambda-over-l", "1"}, "--heights"},
        BadSweep{"heading_beam_sea",
                 {"--heights", "2", "--lambda-over-l", "1", "--heading-deg", "90"},
                 "--heading-deg"},
        BadSweep{
            "window_zero", {"--heights", "2", "--lambda-over-l", "1", "--window", "0"}, "--window"},
        BadSweep{"threads_text",
                 {"--heights", "2", "--lambda-over-l", "1", "--threads", "x"},
                 "--threads"},
        BadSweep{"negative_integral_gain",
                 {"--heights", "2", "--lambda-over-l", "1", "--integral-gain", "-0.1"},
                 "--integral-gain"}),
    [](const auto& test_info) { return test_info.param.name; });

TEST(CliSweep, BadModelNamesTheFlag) {
  const auto r = cli_test::run({"sweep", "kreuzer-wendt-ship-c", "--model", "3dof", "--fn", "0.27",
                                "--heights", "2", "--lambda-over-l", "1"});
  EXPECT_EQ(r.exit_code, 2);
  ASSERT_EQ(r.err_lines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--model"), std::string::npos) << r.err;
}

// Two heights of the quartering-sea law (T = 4.6 + 0.7 (H - 1) s): the CSV has one row per wave
// passage with the columns of the issue, the summary one case per height with its wavelength.
TEST(CliSweep, WritesPassagesAndSummary) {
  cli_test::TempDir dir("sweep");
  const std::string out = (dir / "run").string();
  const auto r =
      cli_test::run({"sweep", "kreuzer-wendt-ship-c", "--model", "4dof", "--fn", "0.2776",
                     "--heading-deg", "30", "--heights", "6:8:2", "--period-law", "4.6,0.7,1",
                     "--transient", "300", "--window", "300", "--out", out, "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  const auto& cases = j["results"]["cases"];
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_DOUBLE_EQ(cases[0]["period"].get<double>(), 8.1);
  EXPECT_NEAR(cases[1]["lambda_over_l"].get<double>(), 9.5 * 9.5 * 9.80665 / (2 * M_PI) / 160.0,
              1e-9);
  std::ifstream csv(out + "/sweep.csv");
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "height,period,lambda_over_l,sample,t,roll,pitch,heave,outcome");
  int rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  EXPECT_EQ(rows, cases[0]["passages"].get<int>() + cases[1]["passages"].get<int>());
  EXPECT_TRUE(std::filesystem::exists(out + "/metadata.json"));
  EXPECT_TRUE(std::filesystem::exists(out + "/cases.csv"));
}

}  // namespace

namespace {

// --checkpoint: a rerun takes every height from the file and prints the same cases; a run with
// other inputs refuses the file.
TEST(CliSweep, CheckpointResumesWithIdenticalCases) {
  cli_test::TempDir dir("sweep-checkpoint");
  const std::string file = (dir / "sweep.jsonl").string();
  const std::vector<std::string> args = {"sweep",         "kreuzer-wendt-ship-c",
                                         "--model",       "4dof",
                                         "--fn",          "0.2776",
                                         "--heading-deg", "30",
                                         "--heights",     "4:8:2",
                                         "--period-law",  "4.6,0.7,1",
                                         "--window",      "300",
                                         "--checkpoint",  file,
                                         "--json"};
  const auto first = cli_test::run(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const auto second = cli_test::run(args);
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const nlohmann::json a = nlohmann::json::parse(first.out), b = nlohmann::json::parse(second.out);
  EXPECT_EQ(a["results"]["cases"], b["results"]["cases"]);
  ASSERT_EQ(a["results"]["cases"].size(), 3u);

  std::vector<std::string> other = args;
  other[9] = "4:10:2";
  const auto refused = cli_test::run(other);
  EXPECT_EQ(refused.exit_code, 2);
  ASSERT_EQ(refused.err_lines().size(), 1u) << refused.err;
  EXPECT_NE(refused.err.find("--checkpoint"), std::string::npos) << refused.err;
}

}  // namespace

namespace {

// --fixed-yaw is part of the run (metadata.json and the checkpoint identity, as
// --integral-gain): a checkpoint of a fixed-yaw sweep refuses a free-yaw rerun, and no height
// broaches.
TEST(CliSweep, FixedYawIsInTheMetadataAndTheCheckpointIdentity) {
  cli_test::TempDir dir("sweep-fixed-yaw");
  const std::string file = (dir / "sweep.jsonl").string();
  std::vector<std::string> args = {"sweep",         "kreuzer-wendt-ship-c",
                                   "--model",       "4dof",
                                   "--fn",          "0.2776",
                                   "--heading-deg", "30",
                                   "--heights",     "6",
                                   "--period-law",  "4.6,0.7,1",
                                   "--transient",   "100",
                                   "--window",      "200",
                                   "--checkpoint",  file,
                                   "--out",         (dir / "out").string(),
                                   "--fixed-yaw"};
  const auto first = cli_test::run(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("yaw fixed"), std::string::npos) << first.out;
  const nlohmann::json meta =
      nlohmann::json::parse(cli_test::read_file(dir / "out" / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["yaw_fixed"], true);
  ASSERT_EQ(meta["results"]["cases"].size(), 1u);
  EXPECT_TRUE(meta["results"]["cases"][0]["broaching_time"].is_null());
  std::cout << "[ sweep CLI ] " << first.out;

  args.pop_back();  // the same sweep with free yaw
  args[19] = (dir / "free").string();
  const auto refused = cli_test::run(args);
  EXPECT_EQ(refused.exit_code, 2);
  ASSERT_EQ(refused.err_lines().size(), 1u) << refused.err;
  EXPECT_NE(refused.err.find("--checkpoint"), std::string::npos) << refused.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "free"));
}

}  // namespace

namespace {

namespace fs = std::filesystem;

// What kill -9 leaves, and a journal edited by hand. After the kill (the journal's last line cut
// short, the dead run's staging directory next to --out) the rerun drops the cut line and
// redoes its height, says it resumed 2 of 3, removes the dead run's directory but keeps a live
// run's, and writes the same journal and cases; metadata.json has the count. A record of the
// wrong type is exit 2 with one line naming the file, the line and the key, and nothing written.
TEST(CliSweep, ResumesAfterKillAndRefusesARecordOfTheWrongType) {
  cli_test::TempDir dir("sweep-journal");
  const std::string file = (dir / "sweep.jsonl").string();
  const auto args = [&](const std::string& out) {
    return std::vector<std::string>{"sweep",         "kreuzer-wendt-ship-c",
                                    "--model",       "4dof",
                                    "--fn",          "0.2776",
                                    "--heading-deg", "30",
                                    "--heights",     "4:8:2",
                                    "--period-law",  "4.6,0.7,1",
                                    "--transient",   "100",
                                    "--window",      "200",
                                    "--checkpoint",  file,
                                    "--out",         (dir / out).string()};
  };
  const auto first = cli_test::run(args("a"));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(cli_test::line_with(first.err, "resumed"), "") << first.err;
  const std::string journal = cli_test::read_file(file);
  ASSERT_EQ(std::count(journal.begin(), journal.end(), '\n'), 4) << journal;  // header, 3 heights

  dir.write("sweep.jsonl", cli_test::cut_last_line(journal));
  const fs::path dead =
                     dir / (".b.capsize-tmp-" + std::to_string(cli_test::exited_pid()) + "-a1B2c3"),
                 live = dir / (".b.capsize-tmp-" + std::to_string(::getpid()) + "-a1B2c3");
  fs::create_directories(dead);
  fs::create_directories(live);
  const auto second = cli_test::run(args("b"));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_EQ(cli_test::line_with(second.err, "cut short"),
            "capsize: " + file +
                ": line 4 was cut short by an interruption: dropped, its task is "
                "redone")
      << second.err;
  EXPECT_EQ(cli_test::line_with(second.err, "resumed"),
            "capsize: resumed 2 of 3 cases from " + file)
      << second.err;
  EXPECT_NE(cli_test::line_with(second.err, "leftover").find(dead.filename().string()),
            std::string::npos)
      << second.err;
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));
  EXPECT_EQ(cli_test::read_file(file), journal);  // the redone height recorded as before
  for (const char* name : {"cases.csv", "sweep.csv"})
    EXPECT_EQ(cli_test::read_file(dir / "b" / name), cli_test::read_file(dir / "a" / name)) << name;
  const nlohmann::json meta =
      nlohmann::json::parse(cli_test::read_file(dir / "b" / "metadata.json"));
  EXPECT_EQ(meta["resumed"], 2);
  EXPECT_EQ(meta["checkpoint"], file);
  EXPECT_EQ(nlohmann::json::parse(cli_test::read_file(dir / "a" / "metadata.json"))["resumed"], 0);

  // The case: "max_roll":"x" in a record used to be read as NaN.
  std::string edited = journal;
  const std::size_t line3 = edited.find('\n', edited.find('\n') + 1) + 1;
  const std::size_t at = edited.find("\"max_roll\":", line3) + 11;
  edited.replace(at, edited.find(',', at) - at, "\"x\"");
  dir.write("sweep.jsonl", edited);
  const auto refused = cli_test::run(args("c"));
  EXPECT_EQ(refused.exit_code, 2);
  ASSERT_EQ(refused.err_lines().size(), 1u) << refused.err;
  EXPECT_EQ(refused.err.rfind(
                "capsize: error: " + file + ": line 3: record.max_roll: must be a number", 0),
            0u)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c"));
  EXPECT_EQ(cli_test::read_file(file), edited);
}

}  // namespace
