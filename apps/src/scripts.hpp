#pragma once
// The Python plot scripts shipped in share/mesofrac/scripts, found relative to the executable
// (the build tree mirrors the install tree).
#include <string>
#include <vector>

namespace mesofrac::app {

std::string scriptPath(const std::string& name);
/// Runs `python3 script args...`; returns its exit status.
int runScript(const std::string& name, const std::vector<std::string>& args);

}  // namespace mesofrac::app
