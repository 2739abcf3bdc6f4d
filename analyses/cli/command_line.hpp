#pragma once
// The command line of `capsize`: the CLI11 app with every subcommand of registry.cpp, parsed,
// apart from running the command, so that main() and the fuzz target
// fuzz/fuzz_command_line.cpp parse the same way.

#include <CLI/CLI.hpp>
#include <iosfwd>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "command.hpp"

namespace capsize_cli {

class CommandLine {
 public:
  CommandLine();  // declares every subcommand and its flags

  /// Parses argv (argv[0] is the program). Returns the exit code when the program ends here:
  /// --help / --version (printed on `out`, 0) or a bad command line (one error line on `err`,
  /// kExitInputError); nothing when the parsed command is to run.
  std::optional<int> parse(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

  /// The parsed command (after parse() returned nothing).
  Command& command();

 private:
  CLI::App app_;
  std::vector<std::pair<CLI::App*, std::unique_ptr<Command>>> subcommands_;
};

}  // namespace capsize_cli
