#pragma once
// All-or-nothing output directories (`--out DIR`). Files are written into a fresh hidden sibling
// of DIR (same parent, hence same file system); commit() renames it to DIR in one step. If the
// run fails before commit(), the destructor removes the staging directory, so a failure never
// leaves partial output behind.
//
// An existing DIR is replaced only if it is empty or was itself written by capsize (it holds the
// marker file kMarkerFile); capsize never deletes a directory it did not create.
//
// The hidden siblings carry the PID of the run that made them (.DIR.capsize-tmp-PID-XXXXXX,
// .DIR.capsize-old-PID-XXXXXX while commit() swaps the old output out). A run killed before it
// could remove them (kill -9, a lost machine) leaves them behind; the next run with the same DIR
// removes those whose process is gone, and says so. A live PID may be another run writing DIR
// at this moment: its directory is kept.

#include <filesystem>
#include <iostream>
#include <string>

namespace analyses {

class OutputDirectory {
 public:
  static constexpr const char* kMarkerFile = ".capsize-output";

  /// Creates the staging directory for `target`, after removing the leftovers of dead runs
  /// (one line on `notices` if there were any). `source` names the flag in errors.
  /// Throws cont::InputError(source, target, reason) if the parent does not exist, the target is
  /// a file or a foreign non-empty directory, or the staging directory cannot be created.
  explicit OutputDirectory(std::filesystem::path target, std::string source = "--out",
                           std::ostream& notices = std::cerr);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;

  const std::filesystem::path& target() const { return target_; }
  const std::filesystem::path& staging() const { return staging_; }
  /// staging()/name: where to write the output file `name`.
  std::filesystem::path file(const std::string& name) const { return staging_ / name; }

  /// Moves the staged directory to target() (replacing a previous capsize output there).
  /// Throws cont::InputError(source, target, reason) if the rename fails; the staged files are
  /// then removed.
  void commit();
  bool committed() const { return committed_; }

 private:
  void check_replaceable() const;

  std::filesystem::path target_, staging_;
  std::string source_;
  bool committed_ = false;
};

}  // namespace analyses
