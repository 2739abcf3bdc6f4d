// capsize: the command-line program (DESIGN.md, "Analyses and the CLI").
// Exit codes: 0 ok, 1 internal error, 2 bad input (cont::InputError or a command-line error),
// 3 numerical failure (cont::NumericalError). Every error is one line on stderr.
#include <unistd.h>

#include <exception>
#include <iostream>
#include <string>

#include "command_line.hpp"
#include "common.hpp"
#include "cont/core/errors.hpp"

int main(int argc, char** argv) {
  using namespace capsize_cli;
  CommandLine command_line;
  if (const auto exit_code = command_line.parse(argc, argv, std::cout, std::cerr))
    return *exit_code;

  Invocation invocation{std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr,
                        ::isatty(STDERR_FILENO) == 1};
  try {
    return command_line.command().run(invocation);
  } catch (const cont::InputError& e) {
    print_error(std::cerr, e.what());
    return kExitInputError;
  } catch (const cont::NumericalError& e) {
    print_error(std::cerr, e.what());
    return kExitNumericalError;
  } catch (const std::exception& e) {
    print_error(std::cerr, std::string("internal error: ") + e.what());
    return kExitInternalError;
  }
}
