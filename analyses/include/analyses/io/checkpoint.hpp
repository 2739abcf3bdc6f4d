#pragma once
// Checkpoints of long batch runs (`--checkpoint FILE`): a JSON-lines file whose first line
// identifies the run (command, inputs, what the records mean) and whose other lines are the
// completed tasks, one JSON object {"task": i, "record": {...}} per line, appended and flushed
// as each task finishes. A run given an existing checkpoint of the same identity skips the
// tasks recorded there, so an interrupted run resumes where it stopped, with identical results
// (doubles are written in round-trip precision, NaN as null).
//
// A last line cut short by the interruption (no newline: what kill -9 leaves) is dropped, its
// task redone, and the run says so. Anything else that is not what this run would have written
// is an InputError, before the file is touched: a checkpoint of a different run (naming the
// flag and the file), or a line or record of the wrong type or shape (naming the file, the line
// and the key). capsize never mixes the results of two runs nor takes a damaged or hand-edited
// record for a result.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace analyses {

/// A value of a checkpoint line with where it is: the file, the line and the key (`max_roll`,
/// `roll[3]`, `cases[2][10]`). Records are read back only through these typed accessors, each
/// of which throws cont::InputError(file, "line N: KEY", reason) for a value of another type,
/// a missing key or element. A view: valid while the line it was made from is.
class CheckpointValue {
 public:
  CheckpointValue(const nlohmann::json& value, std::string file, std::size_t line,
                  std::string key = "");

  CheckpointValue operator[](const std::string& key) const;  // member of an object
  CheckpointValue operator[](std::size_t index) const;       // element of an array
  std::size_t size() const;                                  // elements of an array

  bool is_null() const { return value_->is_null(); }
  /// A double as Checkpoint::number(double) wrote it: a number, null (NaN), "inf" or "-inf".
  double number() const;
  /// As number(), but null is no value (a std::optional written as null).
  std::optional<double> optional_number() const;
  /// An array of number().
  std::vector<double> numbers() const;
  std::string text() const;
  int integer() const;
  std::uint64_t count() const;  // a whole number >= 0

  std::size_t line() const { return line_; }
  /// Throws cont::InputError(file, "line N: KEY", reason): the value does not fit the run.
  [[noreturn]] void reject(const std::string& reason) const;

 private:
  [[noreturn]] void expected(const std::string& what) const;  // "must be WHAT, not VALUE"

  const nlohmann::json* value_;
  std::string file_;
  std::size_t line_;
  std::string key_;
};

class Checkpoint {
 public:
  /// Called with each task index and its record read back from the file, in file order; it
  /// reads the record through the typed accessors (or rejects it), so every record is checked
  /// before the run starts and before the file is rewritten.
  using RecordReader = std::function<void(std::size_t task, const CheckpointValue& record)>;

  /// Opens `path` for the run `identity`: reads the tasks completed by an earlier run with the
  /// same identity (each through `read`), or starts a new file. `flag` names the option in
  /// errors about the file as a whole.
  Checkpoint(std::filesystem::path path, nlohmann::json identity, const RecordReader& read,
             std::string flag = "--checkpoint");

  /// The tasks completed by earlier runs.
  const std::set<std::size_t>& completed() const { return completed_; }

  /// Appends task i's record and flushes it to disk. Thread-safe.
  void record(std::size_t task, const nlohmann::json& record);

  const std::filesystem::path& path() const { return path_; }

  /// Says on `err` what the run takes from the file, one line each: the last line dropped
  /// because an interruption cut it short, and (if `resumed` > 0) "resumed N of M UNIT from
  /// FILE", M being the run's `tasks`.
  void report(std::ostream& err, std::size_t resumed, std::size_t tasks,
              const std::string& unit) const;

  /// A double as JSON: NaN as null, infinities as "inf", "-inf" (read back by
  /// CheckpointValue::number()).
  static nlohmann::json number(double v);

 private:
  std::filesystem::path path_;
  std::string flag_;
  std::set<std::size_t> completed_;
  std::size_t dropped_line_ = 0;  // the line number of a last line cut short, or 0
  std::ofstream out_;
  std::mutex mutex_;
};

}  // namespace analyses
