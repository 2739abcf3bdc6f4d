#include "analyses/io/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <vector>

#include "cont/core/errors.hpp"

#include "analyses/io/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <sstream>
#include <vector>

#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"

namespace analyses {

namespace {

constexpr const char* kFormat = "capsize checkpoint 1";
constexpr std::uintmax_t kMaxJournalBytes = 64u << 20;

// A value as the user would find it in the file, short enough for a one-line error.
std::string quoted(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 40) text = text.substr(0, 37) + "...";
  return text;
}

}  // namespace

CheckpointValue::CheckpointValue(const nlohmann::json& value, std::string file, std::size_t line,
                                 std::string key)
    : value_(&value), file_(std::move(file)), line_(line), key_(std::move(key)) {}

CheckpointValue CheckpointValue::operator[](const std::string& key) const {
  if (!value_->is_object()) expected("an object with the key " + key);
  const std::string path = key_.empty() ? key : key_ + "." + key;
  const auto it = value_->find(key);
  if (it == value_->end()) CheckpointValue(*value_, file_, line_, path).reject("missing");
  return CheckpointValue(*it, file_, line_, path);
}

CheckpointValue CheckpointValue::operator[](std::size_t index) const {
  if (!value_->is_array()) expected("an array");
  const std::string path = key_ + "[" + std::to_string(index) + "]";
  if (index >= value_->size()) CheckpointValue(*value_, file_, line_, path).reject("missing");
  return CheckpointValue((*value_)[index], file_, line_, path);
}

std::size_t CheckpointValue::size() const {
  if (!value_->is_array()) expected("an array");
  return value_->size();
}

double CheckpointValue::number() const {
  if (value_->is_number()) return value_->get<double>();
  if (value_->is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (*value_ == "inf") return std::numeric_limits<double>::infinity();
  if (*value_ == "-inf") return -std::numeric_limits<double>::infinity();
  expected("a number (null for NaN, \"inf\", \"-inf\")");
}

std::optional<double> CheckpointValue::optional_number() const {
  if (value_->is_null()) return std::nullopt;
  return number();
}

std::vector<double> CheckpointValue::numbers() const {
  std::vector<double> values(size());
  for (std::size_t k = 0; k < values.size(); ++k) values[k] = (*this)[k].number();
  return values;
}

std::string CheckpointValue::text() const {
  if (!value_->is_string()) expected("a string");
  return value_->get<std::string>();
}

int CheckpointValue::integer() const {
  using limits = std::numeric_limits<int>;
  if (!value_->is_number_integer()) expected("an integer");
  const bool fits = value_->is_number_unsigned()
                        ? value_->get<std::uint64_t>() <= std::uint64_t{limits::max()}
                        : value_->get<std::int64_t>() >= limits::min() &&
                              value_->get<std::int64_t>() <= limits::max();
  if (!fits) expected("an integer within +-" + std::to_string(limits::max()));
  return value_->get<int>();
}

std::uint64_t CheckpointValue::count() const {
  if (!value_->is_number_unsigned()) expected("a whole number >= 0");
  return value_->get<std::uint64_t>();
}

void CheckpointValue::reject(const std::string& reason) const {
  throw cont::InputError(file_, "line " + std::to_string(line_) + (key_.empty() ? "" : ": " + key_),
                         reason);
}

void CheckpointValue::expected(const std::string& what) const {
  reject("must be " + what + ", not " + quoted(*value_));
}

Checkpoint::Checkpoint(std::filesystem::path path, nlohmann::json identity,
                       const RecordReader& read, std::string flag)
    : path_(std::move(path)), flag_(std::move(flag)) {
  const nlohmann::json header{{"format", kFormat}, {"run", identity}};
  const std::string where = path_.string();
  std::string kept;  // the valid part of an existing file, rewritten below
  if (std::filesystem::exists(path_)) {
    // A journal holds one short line per finished task: 64 MiB is some 200 000 of them.
    const std::string text = cont::read_input_file(path_, flag_, where, kMaxJournalBytes);
    std::vector<std::string> lines;
    std::size_t start = 0;
    bool cut = false;  // the last line has no newline: interrupted while writing it
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) {
        cut = true;
        break;
      }
      lines.push_back(text.substr(start, end - start));
      start = end + 1;
    }
    const std::string cut_text = cut ? text.substr(start) : std::string();
    if (lines.empty() && (!cut || header.dump().starts_with(cut_text))) {
      // An empty file, or a header cut short: a new checkpoint.
      if (cut) dropped_line_ = 1;
    } else {
      nlohmann::json first;
      try {
        if (lines.empty()) throw std::runtime_error("no header");
        first = nlohmann::json::parse(lines.front());
      } catch (const std::exception&) {
        throw cont::InputError(flag_, where,
                               "is not a capsize checkpoint (its first line is not a header)");
      }
      if (!first.is_object() || first.value("format", nlohmann::json()) != kFormat)
        throw cont::InputError(flag_, where, "is not a capsize checkpoint (format)");
      if (first.value("run", nlohmann::json()) != identity)
        throw cont::InputError(flag_, where,
                               "was written by a different run (other command, ship, method or "
                               "grid); use another file or delete it");
      kept = lines.front() + '\n';
      std::map<std::size_t, std::size_t> task_lines;  // task -> its line, for duplicates
      for (std::size_t k = 1; k < lines.size(); ++k) {
        const std::size_t number = k + 1;
        nlohmann::json json;
        try {
          json = nlohmann::json::parse(lines[k]);
        } catch (const nlohmann::json::parse_error&) {
          throw cont::InputError(where, "line " + std::to_string(number),
                                 "is not JSON (a corrupt task record)");
        }
        const CheckpointValue line(json, where, number);
        const CheckpointValue task_value = line["task"];
        const std::uint64_t task = task_value.count();
        if (const auto [it, fresh] = task_lines.emplace(task, number); !fresh)
          task_value.reject(std::to_string(task) + " is recorded twice (lines " +
                            std::to_string(it->second) + " and " + std::to_string(number) + ")");
        read(task, line["record"]);
        completed_.insert(task);
        kept += lines[k] + '\n';
      }
      if (cut) dropped_line_ = lines.size() + 1;
    }
  }
  // Rewrite the valid part (drops a line cut short), then append.
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw cont::InputError(flag_, where, "cannot be written");
  if (kept.empty()) kept = header.dump() + '\n';
  out_ << kept;
  out_.flush();
  if (!out_) throw cont::InputError(flag_, where, "cannot be written");
}

void Checkpoint::record(std::size_t task, const nlohmann::json& record) {
  const std::string line = nlohmann::json{{"task", task}, {"record", record}}.dump() + '\n';
  const std::lock_guard lock(mutex_);
  out_ << line;
  out_.flush();
}

void Checkpoint::report(std::ostream& err, std::size_t resumed, std::size_t tasks,
                        const std::string& unit) const {
  if (dropped_line_ > 0)
    err << "capsize: " << path_.string() << ": line " << dropped_line_
        << " was cut short by an interruption: dropped, its task is redone\n";
  if (resumed > 0)
    err << "capsize: resumed " << resumed << " of " << tasks << ' ' << unit << " from "
        << path_.string() << '\n';
  err << std::flush;
}

nlohmann::json Checkpoint::number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

}  // namespace analyses
