// libFuzzer target: a ship TOML file from memory, read and checked as `capsize ship check`
// does (ship::parse_ship, then the particulars, coefficients and derived values of
// ship_check_json). A rejected file must be a cont::InputError; an accepted one must have every
// number finite, or it was a false accept (abort, so that libFuzzer saves the input).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "cont/core/errors.hpp"
#include "ship/definition/ship_file.hpp"
#include "ship_check.hpp"

namespace {

void require_finite(const nlohmann::json& value, const std::string& path) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    std::fprintf(stderr, "fuzz_ship_file: false accept: %s = %g in an accepted ship\n",
                 path.c_str(), value.get<double>());
    std::abort();
  }
  if (value.is_object())
    for (const auto& [key, item] : value.items()) require_finite(item, path + "." + key);
  if (value.is_array())
    for (std::size_t i = 0; i < value.size(); ++i)
      require_finite(value[i], path + "[" + std::to_string(i) + "]");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // A relative offsets path resolves against the working directory (scripts/fuzz runs the
    // target in an empty one).
    const ship::Ship s = ship::parse_ship(text, "fuzz.toml");
    require_finite(capsize_cli::ship_check_json(s), "ship");
  } catch (const cont::InputError&) {
    // the one handled outcome of a bad file: exit 2 with one line
  }
  return 0;
}
