#include "toml_table.hpp"

#include <cmath>
#include <sstream>

#include "cont/core/errors.hpp"

namespace ship::detail {

namespace {
std::string join(const std::vector<std::string>& list) {
  std::string out;
  for (const auto& s : list) out += (out.empty() ? "" : ", ") + s;
  return out;
}

std::string type_name(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer()) return "an integer";
  if (n.is_floating_point()) return "a number";
  if (n.is_boolean()) return "a boolean";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date/time";
}
}  // namespace

TomlTable::TomlTable(const toml::table& table, std::string prefix, std::string source,
                     const std::vector<std::string>& allowed)
    : table_(&table), prefix_(std::move(prefix)), source_(std::move(source)) {
  restrict_to(allowed, prefix_.empty() ? "top-level keys are" : "[" + prefix_ + "] has");
}

std::string TomlTable::dotted(const std::string& key) const {
  return prefix_.empty() ? key : prefix_ + "." + key;
}

bool TomlTable::has(const std::string& key) const {
  return node(key) != nullptr;
}

void TomlTable::restrict_to(const std::vector<std::string>& allowed,
                            const std::string& context) const {
  for (const auto& a : allowed)
    if (a == "*") return;  // any key (checked by the caller)
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) fail(key, "unknown key; " + context + ": " + join(allowed));
  }
}

void TomlTable::fail(const std::string& key, const std::string& reason) const {
  throw cont::InputError(source_, dotted(key), reason);
}

const toml::node* TomlTable::node(const std::string& key) const {
  return table_->get(key);
}

std::optional<double> TomlTable::number(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  double v;
  if (n->is_integer())
    v = static_cast<double>(n->as_integer()->get());
  else if (n->is_floating_point())
    v = n->as_floating_point()->get();
  else
    fail(key, "expected a number, got " + type_name(*n));
  if (!std::isfinite(v))
    fail(key, "expected a finite number, got " + std::string(std::isnan(v) ? "nan" : "inf"));
  return v;
}

double TomlTable::required_number(const std::string& key, const std::string& what) const {
  if (auto v = number(key)) return *v;
  fail(key, "missing; expected " + what);
}

std::optional<double> TomlTable::number_in(const std::string& key, const cont::Interval& range,
                                           const std::string& what) const {
  const auto v = number(key);
  if (v && !range.contains(*v)) {
    const std::string bound = range.text();
    const bool interval = bound.front() == '(' || bound.front() == '[';
    fail(key, std::string(interval ? "must lie in " : "must be ") + bound + " (" + what +
                  "), got " + cont::shortest_text(*v));
  }
  return v;
}

std::optional<long long> TomlTable::integer_in(const std::string& key, long long lo, long long hi,
                                               const std::string& what) const {
  const auto n = integer(key);
  if (n && (*n < lo || *n > hi))
    fail(key, "must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "] (" + what +
                  "), got " + std::to_string(*n));
  return n;
}

std::optional<long long> TomlTable::integer(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_integer()) fail(key, "expected an integer, got " + type_name(*n));
  return n->as_integer()->get();
}

std::optional<std::string> TomlTable::string(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_string()) fail(key, "expected a string, got " + type_name(*n));
  return std::string(n->as_string()->get());
}

std::optional<std::vector<double>> TomlTable::numbers(const std::string& key) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_array()) fail(key, "expected an array of numbers, got " + type_name(*n));
  std::vector<double> out;
  std::size_t i = 0;
  for (const toml::node& el : *n->as_array()) {
    double v;
    if (el.is_integer())
      v = static_cast<double>(el.as_integer()->get());
    else if (el.is_floating_point())
      v = el.as_floating_point()->get();
    else
      fail(key,
           "expected an array of numbers; element " + std::to_string(i) + " is " + type_name(el));
    if (!std::isfinite(v)) fail(key, "element " + std::to_string(i) + " is not a finite number");
    out.push_back(v);
    ++i;
  }
  return out;
}

std::optional<TomlTable> TomlTable::table(const std::string& key,
                                          const std::vector<std::string>& allowed) const {
  const toml::node* n = node(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "expected a table [" + dotted(key) + "], got " + type_name(*n));
  return TomlTable(*n->as_table(), dotted(key), source_, allowed);
}

std::vector<std::pair<std::string, std::string>> TomlTable::string_entries() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (auto&& [k, v] : *table_) {
    const std::string key(k.str());
    if (!v.is_string())
      fail(key, "expected a string (where the value comes from), got " + type_name(v));
    out.emplace_back(key, std::string(v.as_string()->get()));
  }
  return out;
}

}  // namespace ship::detail
