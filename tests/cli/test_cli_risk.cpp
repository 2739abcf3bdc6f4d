// capsize risk: Monte Carlo over realisations of an irregular sea with Wilson intervals, the
// per-run table and its agreement with the estimates, resuming from a checkpoint (and extending
// the study, and after kill -9), and bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_runner.hpp"
#include "interrupted_run.hpp"

namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::vector<std::string> risk_args(const std::string& runs, const fs::path& out,
                                   const fs::path& checkpoint) {
  return {"risk",          "a2-purse-seiner",
          "--model",       "4dof",
          "--fn",          "0.3",
          "--heading-deg", "-20",
          "--spectrum",    "jonswap",
          "--hs",          "3",
          "--tp",          "7",
          "--components",  "8",
          "--exposure",    "120",
          "--runs",        runs,
          "--threads",     "2",
          "--checkpoint",  checkpoint.string(),
          "--out",         out.string()};
}

TEST(CliRisk, EstimatesFromTheRunsAndResumesFromTheCheckpoint) {
  cli_test::TempDir dir("risk");
  const fs::path checkpoint = dir / "risk.ckpt";
  const auto first = cli_test::run(risk_args("3", dir / "a", checkpoint));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const json meta = json::parse(cli_test::read_file(dir / "a" / "metadata.json"));
  const json& res = meta["results"];
  const auto rows = lines(cli_test::read_file(dir / "a" / "runs.csv"));
  ASSERT_EQ(rows.size(), 4u);  // header + 3 runs
  EXPECT_EQ(rows[0],
            "run,seed,outcome,capsize_time,broaching_time,max_roll_deg,"
            "max_heading_deviation_deg,t_reached,failure");
  int capsized = 0;
  for (std::size_t i = 1; i < rows.size(); ++i)
    capsized += rows[i].find(",capsize,") != std::string::npos;
  EXPECT_EQ(res["capsize"]["events"], capsized);
  EXPECT_EQ(res["capsize"]["runs"], 3);
  EXPECT_EQ(res["completed_runs"], 3);
  EXPECT_LE(res["capsize"]["lower"].get<double>(), res["capsize"]["probability"].get<double>());
  EXPECT_GE(res["capsize"]["upper"].get<double>(), res["capsize"]["probability"].get<double>());
  EXPECT_GT(res["capsize"]["upper"].get<double>(), 0.0);  // never an empty interval
  // Seeds 1, 2, 3: different seas, different motions (the max roll column differs).
  EXPECT_NE(rows[1].substr(4), rows[2].substr(4));
  std::cout << "[ risk CLI ] " << first.out;

  // Extending the study to 4 runs resumes the 3 recorded ones: the same rows, one more.
  const auto second = cli_test::run(risk_args("4", dir / "b", checkpoint));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const json meta2 = json::parse(cli_test::read_file(dir / "b" / "metadata.json"));
  EXPECT_EQ(meta2["results"]["resumed_runs"], 3);
  EXPECT_EQ(meta2["resumed"], 3);
  EXPECT_EQ(meta2["checkpoint"], checkpoint.string());
  EXPECT_EQ(cli_test::line_with(second.err, "resumed"),
            "capsize: resumed 3 of 4 runs from " + checkpoint.string())
      << second.err;
  const auto rows2 = lines(cli_test::read_file(dir / "b" / "runs.csv"));
  ASSERT_EQ(rows2.size(), 5u);
  for (std::size_t i = 0; i < rows.size(); ++i) EXPECT_EQ(rows2[i], rows[i]);
  EXPECT_EQ(rows2[4].rfind("3,4,", 0), 0u) << rows2[4];

  // Another sea state is another study: the checkpoint refuses it.
  auto other = risk_args("4", dir / "c", checkpoint);
  other[11] = "4";  // --hs
  const auto refused = cli_test::run(other);
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--checkpoint"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c"));
}

TEST(CliRisk, BadInputExitsTwoWithoutOutput) {
  cli_test::TempDir dir("risk-bad");
  const fs::path out = dir / "out";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases{
      {{"--runs", "0"}, "--runs"},          {{"--spectrum", "hasselmann"}, "--spectrum"},
      {{"--exposure", "-5"}, "--exposure"}, {{"--confidence", "1.5"}, "--confidence"},
      {{"--model", "3dof"}, "--model"},     {{"--t1", "8"}, "--t1"}};
  for (const auto& [edit, flag] : cases) {
    std::vector<std::string> args = risk_args("2", out, dir / "x.ckpt");
    for (std::size_t i = 0; i + 1 < args.size(); ++i)
      if (args[i] == edit[0] && edit.size() == 2) args[i + 1] = edit[1];
    if (std::find(args.begin(), args.end(), edit[0]) == args.end()) {
      args.push_back(edit[0]);
      args.push_back(edit[1]);
    }
    const auto r = cli_test::run(args);
    EXPECT_EQ(r.exit_code, 2) << flag << ": " << r.err;
    EXPECT_EQ(r.err_lines().size(), 1u) << r.err;
    EXPECT_NE(r.err.find(flag), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << flag;
  }
}

}  // namespace

namespace {

// --fixed-yaw is part of the study (metadata.json, checkpoint identity): a checkpoint of a
// fixed-yaw study refuses a free-yaw rerun; a restrained ship never broaches.
TEST(CliRisk, FixedYawIsPartOfTheStudy) {
  cli_test::TempDir dir("risk-fixed-yaw");
  const fs::path checkpoint = dir / "risk.ckpt";
  std::vector<std::string> args = risk_args("2", dir / "a", checkpoint);
  args.push_back("--fixed-yaw");
  const auto first = cli_test::run(args);
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_NE(first.out.find("yaw fixed"), std::string::npos) << first.out;
  const json meta = json::parse(cli_test::read_file(dir / "a" / "metadata.json"));
  EXPECT_EQ(meta["inputs"]["yaw_fixed"], true);
  EXPECT_EQ(meta["results"]["broaching"]["events"], 0);
  std::cout << "[ risk CLI ] " << first.out;

  const auto refused = cli_test::run(risk_args("2", dir / "b", checkpoint));
  EXPECT_EQ(refused.exit_code, 2);
  EXPECT_NE(refused.err.find("--checkpoint"), std::string::npos) << refused.err;
  EXPECT_FALSE(fs::exists(dir / "b"));
}

}  // namespace

namespace {

// After kill -9 cut the journal's last line short, the rerun drops it, redoes that realisation
// and writes the same rows; a record of the wrong type ("max_roll":"x", which used to be read
// as NaN) is exit 2 with one line naming the file, the line and the key, and nothing written.
TEST(CliRisk, ResumesAfterKillAndRefusesARecordOfTheWrongType) {
  cli_test::TempDir dir("risk-journal");
  const fs::path checkpoint = dir / "risk.ckpt";
  const auto first = cli_test::run(risk_args("2", dir / "a", checkpoint));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const json meta = json::parse(cli_test::read_file(dir / "a" / "metadata.json"));
  EXPECT_EQ(meta["resumed"], 0);
  const std::string journal = cli_test::read_file(checkpoint);

  dir.write("risk.ckpt", cli_test::cut_last_line(journal));
  const auto second = cli_test::run(risk_args("2", dir / "b", checkpoint));
  ASSERT_EQ(second.exit_code, 0) << second.err;
  EXPECT_NE(cli_test::line_with(second.err, "line 3 was cut short"), "") << second.err;
  EXPECT_EQ(cli_test::line_with(second.err, "resumed"),
            "capsize: resumed 1 of 2 runs from " + checkpoint.string())
      << second.err;
  EXPECT_EQ(json::parse(cli_test::read_file(dir / "b" / "metadata.json"))["resumed"], 1);
  EXPECT_EQ(cli_test::read_file(dir / "b" / "runs.csv"),
            cli_test::read_file(dir / "a" / "runs.csv"));
  EXPECT_EQ(cli_test::read_file(checkpoint), journal);

  std::string edited = journal;
  const std::size_t at = edited.find("\"max_roll\":") + 11;  // in line 2, the first record
  edited.replace(at, edited.find(',', at) - at, "\"x\"");
  dir.write("risk.ckpt", edited);
  const auto refused = cli_test::run(risk_args("2", dir / "c", checkpoint));
  EXPECT_EQ(refused.exit_code, 2);
  ASSERT_EQ(refused.err_lines().size(), 1u) << refused.err;
  EXPECT_EQ(refused.err.rfind("capsize: error: " + checkpoint.string() +
                                  ": line 2: record.max_roll: must be a number",
                              0),
            0u)
      << refused.err;
  EXPECT_FALSE(fs::exists(dir / "c"));
  EXPECT_EQ(cli_test::read_file(checkpoint), edited);
}

}  // namespace
