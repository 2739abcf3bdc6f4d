#include "analyses/io/value_range.hpp"

#include <charconv>
#include <cmath>
#include <string>

#include "cont/core/errors.hpp"

namespace analyses {

namespace {
std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}
}  // namespace

double parse_number(std::string_view text, std::string_view flag) {
  const std::string_view s = trim(text);
  double value = 0.0;
  // from_chars rejects a leading '+', which users write; accept it.
  const std::string_view digits = (!s.empty() && s.front() == '+') ? s.substr(1) : s;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size())
    throw cont::InputError(std::string(flag), std::string(text), "not a number");
  if (!std::isfinite(value))
    throw cont::InputError(std::string(flag), std::string(text), "not a finite number");
  return value;
}

double parse_number_in(std::string_view text, std::string_view flag, const cont::Interval& range,
                       std::string_view what) {
  const double v = parse_number(text, flag);
  if (!range.contains(v)) {
    const std::string bound = range.text();
    const bool interval = bound.front() == '(' || bound.front() == '[';
    throw cont::InputError(std::string(flag), std::string(text),
                           std::string(interval ? "must lie in " : "must be ") + bound +
                               (what.empty() ? "" : " (" + std::string(what) + ")"));
  }
  return v;
}

int parse_integer(std::string_view text, std::string_view flag, int min, int max) {
  const std::string_view s = trim(text);
  int value = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
  if (s.empty() || ec != std::errc() || end != s.data() + s.size())
    throw cont::InputError(std::string(flag), std::string(text), "not an integer");
  if (value < min || value > max)
    throw cont::InputError(
        std::string(flag), std::string(text),
        "must be between " + std::to_string(min) + " and " + std::to_string(max));
  return value;
}

ValueRange parse_value_range(std::string_view text, std::string_view flag, std::size_t max_count) {
  const std::string source(flag), key(text);
  const auto colon = text.find(':');
  if (colon == std::string_view::npos) return {{parse_number(text, flag)}, false};

  const auto second = text.find(':', colon + 1);
  if (second == std::string_view::npos || text.find(':', second + 1) != std::string_view::npos)
    throw cont::InputError(source, key, "expected a number or first:last:step");
  // Errors name the whole range text, not just the part that is wrong.
  const auto part = [&](std::string_view piece, const char* what) {
    try {
      return parse_number(piece, flag);
    } catch (const cont::InputError& e) {
      throw cont::InputError(source, key,
                             std::string(what) + " '" + std::string(piece) + "' is " + e.reason());
    }
  };
  const double first = part(text.substr(0, colon), "first value");
  const double last = part(text.substr(colon + 1, second - colon - 1), "last value");
  const double step = part(text.substr(second + 1), "step");
  if (step <= 0.0) throw cont::InputError(source, key, "step must be > 0");
  if (first > last) throw cont::InputError(source, key, "first value is greater than the last");

  const double intervals = (last - first) / step;
  if (!(intervals < static_cast<double>(max_count)))
    throw cont::InputError(source, key,
                           "more than " + std::to_string(max_count) + " values in the range");
  const double rounded = std::round(intervals);
  if (std::abs(intervals - rounded) > 1e-6)
    throw cont::InputError(source, key, "step does not divide last - first");

  const auto count = static_cast<std::size_t>(rounded) + 1;
  ValueRange range{std::vector<double>(count), true};
  for (std::size_t i = 0; i < count; ++i) range.values[i] = first + static_cast<double>(i) * step;
  range.values.back() = last;
  return range;
}

}  // namespace analyses
