#include "mesofrac/io/atomic_output.hpp"

#include "mesofrac/io/output_error.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mesofrac::io {

namespace {

// The temporary files NAME.partial.PID of processes that no longer run (killed while writing):
// removed, so that kills do not pile them up. (A process of another host writing the same name
// through a shared file system would be a conflict anyway.)
void removeOrphanedTemporaries(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path final(name);
  const fs::path directory = final.has_parent_path() ? final.parent_path() : fs::path(".");
  const std::string prefix = final.filename().string() + ".partial.";
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec)) {
    const std::string file = entry.path().filename().string();
    if (file.size() <= prefix.size() || file.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string pid = file.substr(prefix.size());
    if (pid.find_first_not_of("0123456789") != std::string::npos || pid.size() > 9) continue;
    const auto process = static_cast<pid_t>(std::stol(pid));
    if (process != ::getpid() && ::kill(process, 0) != 0 && errno == ESRCH) fs::remove(entry.path(), ec);
  }
}

}  // namespace

std::string finalNameOf(const std::string& temporaryName) {
  const auto at = temporaryName.rfind(".partial.");
  if (at == std::string::npos) return temporaryName;
  const std::string pid = temporaryName.substr(at + 9);
  return !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos ? temporaryName.substr(0, at) : temporaryName;
}

void closeChecked(std::ofstream& out, const std::string& temporaryName) {
  errno = 0;
  out.close();
  if (out.fail()) {
    const int error = errno;
    throw OutputError("cannot write '" + finalNameOf(temporaryName) + "'" +
                             (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
  }
}

AtomicOutput::AtomicOutput(std::vector<std::string> finalNames) : final_(std::move(finalNames)) {
  const std::string suffix = ".partial." + std::to_string(static_cast<long>(::getpid()));
  for (const auto& name : final_) {
    removeOrphanedTemporaries(name);
    temporary_.push_back(name + suffix);
  }
}

AtomicOutput::~AtomicOutput() {
  if (!committed_)
    for (const auto& name : temporary_) std::remove(name.c_str());
}

void AtomicOutput::commit() {
  for (std::size_t i = 0; i < final_.size(); ++i)
    if (std::rename(temporary_[i].c_str(), final_[i].c_str()) != 0)
      throw std::runtime_error("cannot move '" + temporary_[i] + "' to '" + final_[i] + "'");
  committed_ = true;
}

}  // namespace mesofrac::io
