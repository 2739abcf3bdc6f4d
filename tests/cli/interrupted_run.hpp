#pragma once
// What a run killed with kill -9 leaves behind, for the tests of resuming from it: the PID of a
// process that is gone (as in the name of its temporary directory) and a journal whose last line
// was being written.

#include <sys/wait.h>
#include <unistd.h>

#include <sstream>
#include <string>

namespace cli_test {

/// The PID of a process that has exited (a child reaped at once).
inline pid_t exited_pid() {
  const pid_t child = ::fork();
  if (child == 0) ::_exit(0);
  ::waitpid(child, nullptr, 0);
  return child;
}

/// `journal` with its last line cut in the middle, without its newline.
inline std::string cut_last_line(const std::string& journal) {
  const std::size_t last = journal.rfind('\n', journal.size() - 2) + 1;
  return journal.substr(0, last + (journal.size() - last) / 2);
}

/// The first line of `text` containing `part` ("" if none).
inline std::string line_with(const std::string& text, const std::string& part) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (line.find(part) != std::string::npos) return line;
  return "";
}

}  // namespace cli_test
