#pragma once
// Errors as types (DESIGN.md, Conventions). The CLI maps InputError to exit code 2 and
// NumericalError to exit code 3, printing what() as its one line.

#include <stdexcept>
#include <string>

namespace cont {

/// Bad input: a malformed or unphysical file, flag or parameter.
/// `source` is the file path or the flag (e.g. "--steepness"), `key` the offending key or value.
class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string key, std::string reason);
  const std::string& source() const { return source_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string source_, key_, reason_;
};

/// A solver that could not do its job. `algorithm` names it, `tried` says what it tried
/// (iterations, step sizes, tolerances) so the user can act on it.
class NumericalError : public std::runtime_error {
 public:
  NumericalError(std::string algorithm, std::string tried);
  const std::string& algorithm() const { return algorithm_; }
  const std::string& tried() const { return tried_; }

 private:
  std::string algorithm_, tried_;
};

/// A number in a message for people: 10 significant digits ("0.3097694269", "1e-10").
std::string format_number(double v);

}  // namespace cont
