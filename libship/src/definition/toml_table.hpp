#pragma once
// A checked view of one TOML table of a ship file: every accessor validates type and
// finiteness and throws cont::InputError(source, dotted key, reason); keys not in the allowed
// list are rejected up front so that a typo never passes silently. Private to libship.

#include <optional>
#include <string>
#include <vector>

#include <toml++/toml.h>

#include "cont/core/interval.hpp"

namespace ship::detail {

class TomlTable {
 public:
  /// `prefix` is the dotted path of this table ("" for the root, "particulars", ...).
  TomlTable(const toml::table& table, std::string prefix, std::string source,
            const std::vector<std::string>& allowed);

  const std::string& source() const { return source_; }
  std::string dotted(const std::string& key) const;
  bool has(const std::string& key) const;
  /// Reject keys that are not in `allowed` (a narrower list than the constructor's), with
  /// `context` saying why they are not allowed here.
  void restrict_to(const std::vector<std::string>& allowed, const std::string& context) const;

  [[noreturn]] void fail(const std::string& key, const std::string& reason) const;

  std::optional<double> number(const std::string& key) const;
  double required_number(const std::string& key, const std::string& what) const;
  /// A number that must lie in `range` (its documented range, SHIP_FORMAT.md): the error quotes
  /// the range, `what` the value is, and the value in its shortest form (as typed).
  std::optional<double> number_in(const std::string& key, const cont::Interval& range,
                                  const std::string& what) const;
  /// An integer in [lo, hi].
  std::optional<long long> integer_in(const std::string& key, long long lo, long long hi,
                                      const std::string& what) const;
  std::optional<long long> integer(const std::string& key) const;
  std::optional<std::string> string(const std::string& key) const;
  std::optional<std::vector<double>> numbers(const std::string& key) const;
  std::optional<TomlTable> table(const std::string& key,
                                 const std::vector<std::string>& allowed) const;
  /// Keys and string values of a table of strings (the [sources] table).
  std::vector<std::pair<std::string, std::string>> string_entries() const;

 private:
  const toml::node* node(const std::string& key) const;
  const toml::table* table_;
  std::string prefix_, source_;
};

}  // namespace ship::detail
