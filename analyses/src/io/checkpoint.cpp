#include "analyses/io/checkpoint.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "cont/core/errors.hpp"
#include "cont/core/input_file.hpp"

namespace analyses {

namespace {

constexpr const char* kFormat = "capsize checkpoint 1";
constexpr std::uintmax_t kMaxJournalBytes = 64u << 20;

}  // namespace

Checkpoint::Checkpoint(std::filesystem::path path, nlohmann::json identity, std::string flag)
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
    if (lines.empty() && !cut) {
      // An empty file: a new checkpoint.
    } else {
      nlohmann::json first;
      try {
        if (lines.empty()) throw std::runtime_error("no header");
        first = nlohmann::json::parse(lines.front());
      } catch (const std::exception&) {
        throw cont::InputError(flag_, where,
                               "is not a capsize checkpoint (its first line is not a header)");
      }
      if (first.value("format", "") != kFormat)
        throw cont::InputError(flag_, where, "is not a capsize checkpoint (format)");
      if (first["run"] != identity)
        throw cont::InputError(flag_, where,
                               "was written by a different run (other command, ship, method or "
                               "grid); use another file or delete it");
      kept = lines.front() + '\n';
      for (std::size_t k = 1; k < lines.size(); ++k) {
        nlohmann::json line;
        try {
          line = nlohmann::json::parse(lines[k]);
          completed_[line.at("task").get<std::size_t>()] = line.at("record");
        } catch (const std::exception&) {
          throw cont::InputError(
              flag_, where, "line " + std::to_string(k + 1) + " is corrupt (not a task record)");
        }
        kept += lines[k] + '\n';
      }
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
  completed_[task] = record;
}

nlohmann::json Checkpoint::number(double v) {
  if (std::isnan(v)) return nullptr;
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}

double Checkpoint::number(const nlohmann::json& j) {
  if (j.is_number()) return j.get<double>();
  if (j == "inf") return std::numeric_limits<double>::infinity();
  if (j == "-inf") return -std::numeric_limits<double>::infinity();
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace analyses
