#include "cont/core/interval.hpp"

#include <array>
#include <charconv>
#include <cmath>

namespace cont {

bool Interval::contains(double v) const {
  if (!std::isfinite(v)) return false;
  return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
}

namespace {
// Bounds are often computed (1.5 x depth, 1/7): six significant digits, "4.605" not
// "4.6049999999999995".
std::string bound_text(double v) {
  std::array<char, 32> buffer{};
  const auto [end, ec] =
      std::to_chars(buffer.data(), buffer.data() + buffer.size(), v, std::chars_format::general, 6);
  return ec == std::errc() ? std::string(buffer.data(), end) : shortest_text(v);
}
}  // namespace

std::string Interval::text() const {
  if (std::isinf(hi)) return std::string(lo_open ? "> " : ">= ") + bound_text(lo);
  if (std::isinf(lo)) return std::string(hi_open ? "< " : "<= ") + bound_text(hi);
  return std::string(lo_open ? "(" : "[") + bound_text(lo) + ", " + bound_text(hi) +
         (hi_open ? ")" : "]");
}

std::string shortest_text(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), v);
  return ec == std::errc() ? std::string(buffer.data(), end) : std::string("nan");
}

}  // namespace cont
