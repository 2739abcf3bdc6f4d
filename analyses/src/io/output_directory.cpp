#include "analyses/io/output_directory.hpp"

#include <signal.h>  // kill (POSIX)
#include <stdlib.h>  // mkdtemp (POSIX)
#include <unistd.h>  // getpid (POSIX)

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <ostream>
#include <system_error>
#include <vector>

#include "cont/core/errors.hpp"

namespace analyses {

namespace fs = std::filesystem;

namespace {
constexpr const char* kTags[] = {"capsize-tmp", "capsize-old"};

fs::path parent_of(const fs::path& target) {
  return target.parent_path().empty() ? fs::path(".") : target.parent_path();
}

// A unique, hidden sibling of `target` owned by this process: <parent>/.<name>.<tag>-PID-XXXXXX.
fs::path make_unique_sibling(const fs::path& target, const std::string& tag) {
  std::string pattern = (parent_of(target) / ("." + target.filename().string() + "." + tag + "-" +
                                              std::to_string(::getpid()) + "-XXXXXX"))
                            .string();
  std::vector<char> buffer(pattern.begin(), pattern.end());
  buffer.push_back('\0');
  if (mkdtemp(buffer.data()) == nullptr) return {};
  return fs::path(buffer.data());
}

// The PID in the name of a sibling made by make_unique_sibling for `target`, or 0 if `name` is
// not one (another name, or one of an older capsize without the PID).
pid_t sibling_owner(const fs::path& target, const std::string& name) {
  for (const char* tag : kTags) {
    const std::string prefix = "." + target.filename().string() + "." + tag + "-";
    if (!name.starts_with(prefix)) continue;
    const std::string rest = name.substr(prefix.size());  // PID-XXXXXX
    const std::size_t dash = rest.find('-');
    if (dash == std::string::npos) return 0;
    const std::string pid = rest.substr(0, dash), suffix = rest.substr(dash + 1);
    const auto digit = [](unsigned char c) { return std::isdigit(c) != 0; };
    const auto alnum = [](unsigned char c) { return std::isalnum(c) != 0; };
    if (pid.empty() || pid.size() > 9 || !std::all_of(pid.begin(), pid.end(), digit) ||
        suffix.size() != 6 || !std::all_of(suffix.begin(), suffix.end(), alnum))
      return 0;
    return static_cast<pid_t>(std::stol(pid));
  }
  return 0;
}

// Removes the siblings of `target` left by runs that are gone (kill(pid, 0) fails with ESRCH:
// no such process) and returns their names. Only directories, never what a symbolic link
// points to.
std::vector<std::string> remove_leftovers(const fs::path& target) {
  std::vector<std::string> removed;
  std::error_code ec;
  for (const fs::directory_entry& entry : fs::directory_iterator(parent_of(target), ec)) {
    const std::string name = entry.path().filename().string();
    const pid_t owner = sibling_owner(target, name);
    if (owner <= 0 || !entry.is_directory(ec) || entry.is_symlink(ec)) continue;
    if (::kill(owner, 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    if (fs::remove_all(entry.path(), ec) != static_cast<std::uintmax_t>(-1) && !ec)
      removed.push_back(name);
  }
  return removed;
}

// "out/" and "out" name the same directory; keep the name without the trailing separator.
fs::path normalise(fs::path p) {
  p = p.lexically_normal();
  if (!p.empty() && p.filename().empty()) p = p.parent_path();
  return p;
}
}  // namespace

OutputDirectory::OutputDirectory(fs::path target, std::string source, std::ostream& notices)
    : target_(normalise(std::move(target))), source_(std::move(source)) {
  const std::string key = target_.string();
  if (target_.empty() || target_ == "." || target_ == "..")
    throw cont::InputError(source_, key, "name a new or capsize-written directory");
  const fs::path parent = parent_of(target_);
  std::error_code ec;
  if (!fs::is_directory(parent, ec))
    throw cont::InputError(source_, key, "parent directory " + parent.string() + " does not exist");
  check_replaceable();
  if (const std::vector<std::string> removed = remove_leftovers(target_); !removed.empty()) {
    std::string names;
    for (const std::string& name : removed) names += (names.empty() ? "" : ", ") + name;
    notices << "capsize: removed " << removed.size() << " leftover "
            << (removed.size() == 1 ? "directory" : "directories") << " of interrupted runs in "
            << parent.string() << ": " << names << '\n'
            << std::flush;
  }
  staging_ = make_unique_sibling(target_, kTags[0]);
  if (staging_.empty())
    throw cont::InputError(
        source_, key, std::string("cannot create a directory next to it: ") + std::strerror(errno));
  // mkdtemp makes it private (0700); the output is an ordinary directory (0755).
  fs::permissions(staging_,
                  fs::perms::owner_all | fs::perms::group_read | fs::perms::group_exec |
                      fs::perms::others_read | fs::perms::others_exec,
                  ec);
  std::ofstream(staging_ / kMarkerFile) << "written by capsize\n";
}

OutputDirectory::~OutputDirectory() {
  if (committed_ || staging_.empty()) return;
  std::error_code ec;  // never throw from a destructor; best effort
  fs::remove_all(staging_, ec);
}

void OutputDirectory::check_replaceable() const {
  std::error_code ec;
  const auto status = fs::symlink_status(target_, ec);
  if (!fs::exists(status)) return;
  const std::string key = target_.string();
  if (!fs::is_directory(status))
    throw cont::InputError(source_, key, "exists and is not a directory");
  if (fs::is_empty(target_, ec) || fs::exists(target_ / kMarkerFile, ec)) return;
  throw cont::InputError(source_, key,
                         "directory exists and was not written by capsize; refusing to replace it");
}

void OutputDirectory::commit() {
  if (committed_) return;
  const std::string key = target_.string();
  std::error_code ec;
  check_replaceable();
  fs::path previous;
  if (fs::exists(fs::symlink_status(target_, ec)) && !fs::is_empty(target_, ec)) {
    // rename(2) replaces an empty directory but not a full one: move the old output aside
    // (onto a fresh empty directory), then move the new one in.
    previous = make_unique_sibling(target_, kTags[1]);
    if (previous.empty())
      throw cont::InputError(
          source_, key,
          std::string("cannot move the previous output aside: ") + std::strerror(errno));
    fs::rename(target_, previous, ec);
    if (ec) {
      fs::remove(previous, ec);
      throw cont::InputError(source_, key,
                             "cannot move the previous output aside: " + ec.message());
    }
  }
  fs::rename(staging_, target_, ec);
  if (ec) {
    if (!previous.empty()) fs::rename(previous, target_, ec);
    throw cont::InputError(source_, key, "cannot move the output into place: " + ec.message());
  }
  committed_ = true;
  if (!previous.empty()) fs::remove_all(previous, ec);
}

}  // namespace analyses
