#pragma once
// Values of a swept input given on the command line: a single number "1.5" or an inclusive range
// "first:last:step" ("1.0:3.0:0.025" is 81 values). The count is round((last - first)/step) + 1,
// so that ranges written in decimal survive binary floating point; every value is computed as
// first + i step (no accumulated round-off) and the last one is exactly `last`.

#include <string>
#include <string_view>
#include <vector>

#include "cont/core/interval.hpp"

namespace analyses {

struct ValueRange {
  std::vector<double> values;
  bool is_range = false;  // true if given as first:last:step (even when it holds one value)

  std::size_t size() const { return values.size(); }
  double front() const { return values.front(); }
  double back() const { return values.back(); }
};

/// Parses `text` given to `flag`. Throws cont::InputError(flag, text, reason) for a non-numeric
/// or non-finite number, a step <= 0, first > last, a step that does not divide the range (by
/// more than 1e-6 of a step) or more than `max_count` values.
ValueRange parse_value_range(std::string_view text, std::string_view flag,
                             std::size_t max_count = 1'000'000);

/// Parses one finite number given to `flag` (the whole text must be the number).
/// Throws cont::InputError(flag, text, "not a number") otherwise.
double parse_number(std::string_view text, std::string_view flag);

/// Parses one number given to `flag` that must lie in `range`, its documented range; the error
/// quotes the text as typed: cont::InputError(flag, text, "must lie in (0, 10]" + what).
double parse_number_in(std::string_view text, std::string_view flag, const cont::Interval& range,
                       std::string_view what = "");

/// Parses one integer in [min, max] given to `flag`; throws cont::InputError otherwise.
int parse_integer(std::string_view text, std::string_view flag, int min, int max);

}  // namespace analyses
