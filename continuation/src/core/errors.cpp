#include "cont/core/errors.hpp"

#include <sstream>

namespace cont {

InputError::InputError(std::string source, std::string key, std::string reason)
    // An empty key (a required flag that is missing) is left out, not shown as ": :".
    : std::runtime_error(source + ": " + (key.empty() ? "" : key + ": ") + reason),
      source_(std::move(source)),
      key_(std::move(key)),
      reason_(std::move(reason)) {}

NumericalError::NumericalError(std::string algorithm, std::string tried)
    : std::runtime_error(algorithm + " failed: " + tried),
      algorithm_(std::move(algorithm)),
      tried_(std::move(tried)) {}

std::string format_number(double v) {
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace cont
