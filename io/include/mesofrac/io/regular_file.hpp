#pragma once
// Files named in inputs are read only when they are regular files of a sane size: a directory,
// a device (/dev/zero), a FIFO or a socket would read as empty text, never end, or block.
#include <cstdint>
#include <string>

namespace mesofrac::io {

/// Empty if `path` is a readable regular file of at most `maxBytes`; otherwise why not, as a
/// phrase for an error message ("the file does not exist", "it is a directory, not a file", ...).
std::string regularFileProblem(const std::string& path, std::uintmax_t maxBytes = std::uintmax_t(1) << 40);

/// The whole content of a regular text file of at most `maxBytes` (input files: 16 MiB). Throws
/// std::runtime_error with regularFileProblem's phrase.
std::string readRegularTextFile(const std::string& path, std::uintmax_t maxBytes = std::uintmax_t(16) << 20);

}  // namespace mesofrac::io
