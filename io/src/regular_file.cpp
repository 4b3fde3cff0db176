#include "mesofrac/io/regular_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mesofrac::io {

std::string regularFileProblem(const std::string& path, std::uintmax_t maxBytes) {
  if (path.empty()) return "no file name";
  struct stat s {};
  if (::stat(path.c_str(), &s) != 0)
    return errno == ENOENT ? "the file does not exist" : std::string("the file cannot be opened (") + std::strerror(errno) + ")";
  if (S_ISDIR(s.st_mode)) return "it is a directory, not a file";
  if (!S_ISREG(s.st_mode)) return "it is not a regular file (a device, FIFO or socket)";
  if (static_cast<std::uintmax_t>(s.st_size) > maxBytes)
    return "the file is too large (" + std::to_string(s.st_size) + " bytes, at most " + std::to_string(maxBytes) + ")";
  if (!std::ifstream(path)) return "the file cannot be opened (no read permission)";
  return "";
}

std::string readRegularTextFile(const std::string& path, std::uintmax_t maxBytes) {
  const std::string problem = regularFileProblem(path, maxBytes);
  if (!problem.empty()) throw std::runtime_error(problem);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw std::runtime_error("the file cannot be read");
  return text.str();
}

}  // namespace mesofrac::io
