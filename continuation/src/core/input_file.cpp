#include "cont/core/input_file.hpp"

#include <fstream>
#include <system_error>

#include "cont/core/errors.hpp"

namespace cont {

namespace {
std::string kind(const std::filesystem::file_status& s) {
  using std::filesystem::file_type;
  switch (s.type()) {
    case file_type::directory:
      return "a directory";
    case file_type::fifo:
      return "a FIFO";
    case file_type::character:
      return "a character device";
    case file_type::block:
      return "a block device";
    case file_type::socket:
      return "a socket";
    default:
      return "not a plain file";
  }
}
}  // namespace

std::string read_input_file(const std::filesystem::path& path, const std::string& source,
                            const std::string& key, std::uintmax_t max_bytes) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(source, key, "no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(source, key, "not a regular file (" + kind(status) + ")");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(source, key, "cannot read the file size");
  if (size > max_bytes)
    throw InputError(source, key,
                     "file of " + std::to_string(size) + " bytes exceeds the limit of " +
                         std::to_string(max_bytes) + " bytes");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(source, key, "cannot be read");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  // A file that grew while being read is cut at the checked size; one that shrank is shorter.
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

}  // namespace cont
