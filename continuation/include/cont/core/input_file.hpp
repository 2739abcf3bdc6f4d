#pragma once
// Reading an input file (ship file, offsets CSV, scatter table, checkpoint journal) with its
// limits checked first: a directory, a device such as /dev/zero or /dev/urandom, or a FIFO would
// otherwise be read until memory runs out or forever.

#include <cstdint>
#include <filesystem>
#include <string>

namespace cont {

/// Largest input file read whole (16 MiB; the largest shipped input is under 100 kB).
inline constexpr std::uintmax_t kMaxInputFileBytes = 16u << 20;

/// The contents of `path`, which must be a regular file of at most `max_bytes`. Throws
/// cont::InputError(source, key, reason) otherwise, e.g. ("hull.csv", "offsets", "not a regular
/// file (a directory)").
std::string read_input_file(const std::filesystem::path& path, const std::string& source,
                            const std::string& key, std::uintmax_t max_bytes = kMaxInputFileBytes);

}  // namespace cont
