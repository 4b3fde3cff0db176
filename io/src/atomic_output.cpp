#include "mesofrac/io/atomic_output.hpp"

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>

#include <cstdio>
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
