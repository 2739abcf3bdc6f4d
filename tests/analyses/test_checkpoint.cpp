// Checkpoint journals (`--checkpoint FILE`): records read back exactly; every value read by
// type, so a record of the wrong type or shape is an InputError naming the file, the line and the
// key, before the file is touched; a last line cut short (what kill -9 leaves) is dropped and
// reported, and the run goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "analyses/io/checkpoint.hpp"
#include "cont/core/errors.hpp"

namespace {

namespace fs = std::filesystem;
using analyses::Checkpoint;
using analyses::CheckpointValue;
using json = nlohmann::json;

const json kIdentity{{"command", "test"}, {"grid", {1, 2, 3}}};

class CheckpointTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("capsize-checkpoint-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    file_ = dir_ / "run.jsonl";
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string text() const {
    std::ifstream in(file_, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }
  void write(const std::string& text) const { std::ofstream(file_, std::ios::binary) << text; }

  // A journal of tasks 0 and 1 written through Checkpoint (record {"max_roll": x, ...}).
  std::string two_tasks() const {
    Checkpoint c(file_, kIdentity, [](std::size_t, const CheckpointValue&) {});
    c.record(0, {{"max_roll", Checkpoint::number(0.125)}, {"outcome", "periodic"}, {"k", 2}});
    c.record(1, {{"max_roll", Checkpoint::number(std::nan(""))}, {"outcome", "capsize"}, {"k", 0}});
    return text();
  }

  // Opens the journal, reading max_roll, outcome and k of every record.
  std::map<std::size_t, double> read_back(std::ostream* report = nullptr) const {
    std::map<std::size_t, double> max_roll;
    Checkpoint c(file_, kIdentity, [&](std::size_t task, const CheckpointValue& r) {
      max_roll[task] = r["max_roll"].number();
      r["outcome"].text();
      r["k"].integer();
    });
    if (report) c.report(*report, max_roll.size(), 3, "cases");
    return max_roll;
  }

  // The InputError of opening the journal as it is now (and that the file was left as it was).
  cont::InputError error_of(const std::string& journal) const {
    write(journal);
    try {
      read_back();
    } catch (const cont::InputError& e) {
      EXPECT_EQ(text(), journal) << "the file was rewritten";
      return e;
    }
    ADD_FAILURE() << "accepted: " << journal;
    return cont::InputError("", "", "");
  }

  fs::path dir_, file_;
};

// Replaces the first `from` in `text` by `to`.
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST_F(CheckpointTest, RecordsReadBackExactly) {
  {
    Checkpoint c(file_, kIdentity, [](std::size_t, const CheckpointValue&) { FAIL(); });
    EXPECT_TRUE(c.completed().empty());
    c.record(2, {{"v",
                  {Checkpoint::number(0.1), Checkpoint::number(1.0 / 3.0),
                   Checkpoint::number(std::numeric_limits<double>::infinity()),
                   Checkpoint::number(-std::numeric_limits<double>::infinity()),
                   Checkpoint::number(std::nan(""))}},
                 {"t", json()},
                 {"n", -7},
                 {"seed", 18446744073709551615ull},
                 {"s", "capsize"}});
  }
  std::vector<double> v;
  Checkpoint c(file_, kIdentity, [&](std::size_t task, const CheckpointValue& r) {
    EXPECT_EQ(task, 2u);
    EXPECT_EQ(r.line(), 2u);
    v = r["v"].numbers();
    EXPECT_FALSE(r["t"].optional_number().has_value());
    EXPECT_TRUE(std::isnan(r["t"].number()));
    EXPECT_EQ(r["n"].integer(), -7);
    EXPECT_EQ(r["seed"].count(), 18446744073709551615ull);
    EXPECT_EQ(r["s"].text(), "capsize");
  });
  EXPECT_EQ(c.completed(), std::set<std::size_t>{2});
  ASSERT_EQ(v.size(), 5u);
  EXPECT_EQ(v[0], 0.1);
  EXPECT_EQ(v[1], 1.0 / 3.0);
  EXPECT_EQ(v[2], std::numeric_limits<double>::infinity());
  EXPECT_EQ(v[3], -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(v[4]));
}

// The case: "max_roll":"x" used to be read as NaN. Now it, and every other value of
// the wrong type or shape, is refused with the file, the line and the key.
TEST_F(CheckpointTest, ValueOfTheWrongTypeNamesFileLineAndKey) {
  const std::string good = two_tasks();
  const cont::InputError e = error_of(edited(good, "\"max_roll\":0.125", "\"max_roll\":\"x\""));
  EXPECT_EQ(e.source(), file_.string());
  EXPECT_EQ(e.key(), "line 2: record.max_roll");
  EXPECT_NE(e.reason().find("must be a number"), std::string::npos) << e.reason();
  EXPECT_NE(e.reason().find("\"x\""), std::string::npos) << e.reason();
  EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);

  const std::map<std::string, std::pair<std::string, std::string>> cases{
      {"string for text", {"\"outcome\":\"capsize\"", "\"outcome\":7"}},
      {"fraction for integer", {"\"k\":0", "\"k\":0.5"}},
      {"integer beyond int", {"\"k\":0", "\"k\":3000000000"}},
      {"missing key", {",\"outcome\":\"capsize\"", ""}},
      {"string for number", {"\"max_roll\":null", "\"max_roll\":\"nan\""}},
      {"object for number", {"\"max_roll\":null", "\"max_roll\":{}"}}};
  const std::map<std::string, std::string> key{{"string for text", "line 3: record.outcome"},
                                               {"fraction for integer", "line 3: record.k"},
                                               {"integer beyond int", "line 3: record.k"},
                                               {"missing key", "line 3: record.outcome"},
                                               {"string for number", "line 3: record.max_roll"},
                                               {"object for number", "line 3: record.max_roll"}};
  for (const auto& [name, edit] : cases) {
    const cont::InputError bad = error_of(edited(good, edit.first, edit.second));
    EXPECT_EQ(bad.key(), key.at(name)) << name << ": " << bad.what();
  }
}

TEST_F(CheckpointTest, LineOfTheWrongShapeNamesIt) {
  const std::string good = two_tasks();
  EXPECT_EQ(error_of(edited(good, "\"task\":1", "\"task\":-1")).key(), "line 3: task");
  EXPECT_EQ(error_of(edited(good, "\"task\":1", "\"task\":\"1\"")).key(), "line 3: task");
  const cont::InputError twice = error_of(edited(good, "\"task\":1", "\"task\":0"));
  EXPECT_EQ(twice.key(), "line 3: task");
  EXPECT_NE(twice.reason().find("lines 2 and 3"), std::string::npos) << twice.reason();
  EXPECT_EQ(error_of(edited(good, "\"task\":1", "\"tusk\":1")).key(), "line 3: task");
  const std::size_t second = good.find('\n') + 1;
  EXPECT_EQ(error_of(good.substr(0, second) + "[1,2]\n" + good.substr(second)).key(), "line 2");
  // Not JSON: corrupt, unless it is the last line without its newline (below).
  EXPECT_EQ(error_of(good.substr(0, second) + "{\"task\":\n" + good.substr(second)).key(),
            "line 2");
}

// kill -9 while a line was being written: the cut line is dropped, said so, and the file is
// rewritten without it, so the redone task's record follows the complete ones.
TEST_F(CheckpointTest, LastLineCutShortIsDroppedAndReported) {
  const std::string good = two_tasks();
  write(good.substr(0, good.size() - 12));
  std::ostringstream report;
  const std::map<std::size_t, double> read = read_back(&report);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read.at(0), 0.125);
  EXPECT_EQ(report.str(), "capsize: " + file_.string() +
                              ": line 3 was cut short by an interruption: dropped, its task is "
                              "redone\ncapsize: resumed 1 of 3 cases from " +
                              file_.string() + "\n");
  EXPECT_EQ(text(), good.substr(0, good.find('\n', good.find('\n') + 1) + 1));

  // A header cut short (killed at once) is a new journal.
  write(good.substr(0, 20));
  std::ostringstream fresh;
  EXPECT_TRUE(read_back(&fresh).empty());
  EXPECT_NE(fresh.str().find("line 1 was cut short"), std::string::npos) << fresh.str();
  EXPECT_EQ(text(), good.substr(0, good.find('\n') + 1));

  // Nothing dropped and nothing resumed: nothing said.
  std::ostringstream quiet;
  read_back(&quiet);
  EXPECT_EQ(quiet.str(), "");
}

TEST_F(CheckpointTest, ReaderRejectionNamesTheRecord) {
  two_tasks();
  try {
    Checkpoint c(file_, kIdentity, [](std::size_t task, const CheckpointValue& r) {
      if (task == 1) r.reject("task 1 is beyond the grid");
    });
    FAIL();
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), file_.string());
    EXPECT_EQ(e.key(), "line 3: record");
  }
}

TEST_F(CheckpointTest, AnotherRunIsRefusedNamingTheFlag) {
  two_tasks();
  try {
    Checkpoint c(file_, json{{"command", "other"}}, [](std::size_t, const CheckpointValue&) {});
    FAIL();
  } catch (const cont::InputError& e) {
    EXPECT_EQ(e.source(), "--checkpoint");
    EXPECT_EQ(e.key(), file_.string());
  }
  write("5\n");
  EXPECT_THROW(Checkpoint(file_, kIdentity, [](std::size_t, const CheckpointValue&) {}),
               cont::InputError);
}

}  // namespace
