// All-or-nothing output directories: nothing appears until commit(); a failure (exception before
// commit) leaves no file and no staging directory; only capsize-written directories are replaced;
// the staging directories a killed run left behind are removed by the next run, those of live
// runs kept.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "analyses/io/csv.hpp"
#include "analyses/io/output_directory.hpp"
#include "cont/core/errors.hpp"

namespace {

namespace fs = std::filesystem;

class OutputDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("capsize-outdir-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Entries of root_ (the target and any leftover staging directories).
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(root_), {}));
  }

  fs::path root_;
};

TEST_F(OutputDirectoryTest, CommitMovesEverythingIntoPlace) {
  const fs::path target = root_ / "out";
  {
    analyses::OutputDirectory out(target.string() + "/");  // trailing slash as users type it
    std::ofstream(out.file("a.csv")) << "x\n1\n";
    EXPECT_FALSE(fs::exists(target));
    EXPECT_EQ(out.staging().parent_path(), root_);
    out.commit();
  }
  EXPECT_TRUE(fs::exists(target / "a.csv"));
  EXPECT_TRUE(fs::exists(target / analyses::OutputDirectory::kMarkerFile));
  EXPECT_EQ(entries(), 1u);
}

TEST_F(OutputDirectoryTest, FailureBeforeCommitLeavesNothing) {
  const fs::path target = root_ / "out";
  try {
    analyses::OutputDirectory out(target);
    analyses::CsvWriter csv(out.file("partial.csv"), {"a", "b"});
    csv << 1.0 << 2.0;
    csv.end_row();
    throw std::runtime_error("solver failed half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_FALSE(fs::exists(target));
  EXPECT_EQ(entries(), 0u);
}

TEST_F(OutputDirectoryTest, ReplacesPreviousCapsizeOutputOnly) {
  const fs::path target = root_ / "out";
  for (int run = 0; run < 2; ++run) {
    analyses::OutputDirectory out(target);
    std::ofstream(out.file("run.txt")) << run;
    out.commit();
  }
  std::ifstream in(target / "run.txt");
  int run = -1;
  in >> run;
  EXPECT_EQ(run, 1);
  EXPECT_EQ(entries(), 1u);

  // A failed third run keeps the second one intact.
  try {
    analyses::OutputDirectory out(target);
    std::ofstream(out.file("run.txt")) << 2;
    throw std::runtime_error("failed");
  } catch (const std::runtime_error&) {
  }
  std::ifstream again(target / "run.txt");
  again >> run;
  EXPECT_EQ(run, 1);
  EXPECT_EQ(entries(), 1u);

  // A foreign non-empty directory and a file are refused, untouched.
  const fs::path foreign = root_ / "mine";
  fs::create_directories(foreign);
  std::ofstream(foreign / "thesis.tex") << "precious";
  EXPECT_THROW(analyses::OutputDirectory{foreign}, cont::InputError);
  EXPECT_TRUE(fs::exists(foreign / "thesis.tex"));
  std::ofstream(root_ / "file") << "x";
  EXPECT_THROW(analyses::OutputDirectory{root_ / "file"}, cont::InputError);
}

TEST_F(OutputDirectoryTest, MissingParentIsAnInputErrorNamingTheFlag) {
  try {
    analyses::OutputDirectory out(root_ / "no" / "such" / "dir");
    FAIL();
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), "--out");
    EXPECT_NE(e.reason().find("does not exist"), std::string::npos);
  }
  EXPECT_EQ(entries(), 0u);
}

// What kill -9 leaves (a staging or swapped-out directory of a process that is gone) is removed
// by the next run for the same target, with one line saying so; a directory of a live process
// (this test's), one without a PID (older capsize) and one of another target are kept.
TEST_F(OutputDirectoryTest, LeftoversOfDeadRunsAreRemovedThoseOfLiveRunsKept) {
  const pid_t child = ::fork();  // a PID that is certainly gone once reaped
  if (child == 0) ::_exit(0);
  ASSERT_GT(child, 0);
  ::waitpid(child, nullptr, 0);
  const std::string dead = std::to_string(child), live = std::to_string(::getpid());
  const std::vector<std::string> gone{".out.capsize-tmp-" + dead + "-a1B2c3",
                                      ".out.capsize-old-" + dead + "-Zz9Yy8"};
  const std::vector<std::string> kept{".out.capsize-tmp-" + live + "-a1B2c3",
                                      ".out.capsize-tmp-q1W2e3",
                                      ".other.capsize-tmp-" + dead + "-a1B2c3"};
  for (const auto& names : {gone, kept})
    for (const std::string& name : names) {
      fs::create_directories(root_ / name);
      std::ofstream(root_ / name / analyses::OutputDirectory::kMarkerFile)
          << "written by capsize\n";
      std::ofstream(root_ / name / "sweep.csv") << "height\n6\n";
    }

  std::ostringstream notices;
  {
    analyses::OutputDirectory out(root_ / "out", "--out", notices);
    EXPECT_EQ(out.staging().filename().string().rfind(".out.capsize-tmp-" + live + "-", 0), 0u)
        << out.staging();
    out.commit();
  }
  for (const std::string& name : gone) EXPECT_FALSE(fs::exists(root_ / name)) << name;
  for (const std::string& name : kept) EXPECT_TRUE(fs::exists(root_ / name / "sweep.csv")) << name;
  EXPECT_TRUE(fs::exists(root_ / "out"));
  const std::string text = notices.str();
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_EQ(text.rfind("capsize: removed 2 leftover directories", 0), 0u) << text;
  for (const std::string& name : gone) EXPECT_NE(text.find(name), std::string::npos) << text;

  // Nothing left over: nothing said.
  std::ostringstream quiet;
  analyses::OutputDirectory again(root_ / "out", "--out", quiet);
  EXPECT_EQ(quiet.str(), "");
}

TEST(Csv, NumbersRoundTripAndTextIsQuoted) {
  for (double v : {0.1, 1.0 / 3.0, 1e-300, -2.5e17, 34.5})
    EXPECT_EQ(std::stod(analyses::format_number(v)), v);
  EXPECT_EQ(analyses::format_number(std::nan("")), "nan");
  EXPECT_EQ(analyses::format_number(0.1), "0.1");
  const fs::path file = fs::temp_directory_path() / "capsize-csv-test.csv";
  {
    analyses::CsvWriter csv(file, {"x", "label"});
    csv << 0.25 << std::string_view("a,\"b\"");
    csv.end_row();
    csv << 1.0;
    EXPECT_THROW(csv.end_row(), std::logic_error);
  }
  std::ifstream in(file);
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  EXPECT_EQ(header, "x,label");
  EXPECT_EQ(row, "0.25,\"a,\"\"b\"\"\"");
  fs::remove(file);
}

}  // namespace
