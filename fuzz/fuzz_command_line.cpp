// libFuzzer target: the command line of `capsize` (capsize_cli::CommandLine, the parser main()
// uses, with every subcommand and flag), parsed but not run. The input is the argument list,
// one argument per line (an empty line is an empty argument), so that the seeds in
// fuzz/corpus/fuzz_command_line/ read as command lines. Bad command lines are handled inside
// parse() (CLI11's errors, exit 2); a cont::InputError may also end it; anything else escapes
// and is a finding.
#include <cstdint>
#include <ostream>
#include <streambuf>
#include <string>
#include <string_view>
#include <vector>

#include "command_line.hpp"
#include "cont/core/errors.hpp"

namespace {

// Help and error text go nowhere: printing them is not what is tested, and would flood the log.
class NullBuffer : public std::streambuf {
 protected:
  int overflow(int c) override { return c; }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> arguments{"capsize"};
  for (std::size_t start = 0; start <= text.size();) {
    const std::size_t end = std::min(text.find('\n', start), text.size());
    arguments.emplace_back(text.substr(start, end - start));
    start = end + 1;
  }
  if (!text.empty() && text.back() == '\n') arguments.pop_back();  // the last line's newline
  std::vector<const char*> argv;
  for (const auto& a : arguments) argv.push_back(a.c_str());

  NullBuffer buffer;
  std::ostream null(&buffer);
  try {
    capsize_cli::CommandLine command_line;
    command_line.parse(static_cast<int>(argv.size()), argv.data(), null, null);
  } catch (const cont::InputError&) {
  }
  return 0;
}
