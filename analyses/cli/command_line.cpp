#include "command_line.hpp"

#include <stdexcept>
#include <string>

#include "analyses/version.hpp"
#include "common.hpp"

namespace capsize_cli {

CommandLine::CommandLine()
    : app_{"capsize: where ships capsize, by numerical bifurcation analysis", "capsize"} {
  app_.set_version_flag("--version", analyses::version());
  app_.require_subcommand(1);
  for (const auto& spec : commands()) {
    CLI::App* sub = app_.add_subcommand(spec.name, spec.summary);
    auto command = spec.make();
    command->declare(*sub);
    subcommands_.emplace_back(sub, std::move(command));
  }
}

std::optional<int> CommandLine::parse(int argc, const char* const* argv, std::ostream& out,
                                      std::ostream& err) {
  std::string known;
  for (const auto& spec : commands()) known += (known.empty() ? "" : ", ") + std::string(spec.name);
  // CLI11 says only "A subcommand is required" for both of these; name what is wrong.
  if (argc < 2) {
    print_error(err, "SUBCOMMAND: missing; known: " + known + " (capsize --help)");
    return kExitInputError;
  }
  if (const std::string first = argv[1]; first.empty() || first[0] != '-') {
    bool found = false;
    for (const auto& spec : commands()) found = found || first == spec.name;
    if (!found) {
      print_error(err, "SUBCOMMAND: " + first + ": unknown subcommand; known: " + known);
      return kExitInputError;
    }
  }

  try {
    app_.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return app_.exit(e, out, err);
  } catch (const CLI::ParseError& e) {
    // "A subcommand is required" from a command with subcommands (`capsize ship`): name it.
    for (const auto& [sub, command] : subcommands_) {
      if (!sub->parsed() || sub->get_require_subcommand_min() == 0 ||
          !sub->get_subcommands().empty())
        continue;
      std::string names;
      for (const CLI::App* s : sub->get_subcommands({}))
        names += (names.empty() ? "" : ", ") + s->get_name();
      print_error(err, sub->get_name() + ": SUBCOMMAND: missing or unknown; known: " + names);
      return kExitInputError;
    }
    print_error(err, e.what());
    return kExitInputError;
  }
  return std::nullopt;
}

Command& CommandLine::command() {
  for (auto& [sub, command] : subcommands_)
    if (sub->parsed()) return *command;
  // require_subcommand(1): a parse that returned nothing has parsed exactly one.
  throw std::logic_error("CommandLine::command: no subcommand parsed");
}

}  // namespace capsize_cli
