#include "scripts.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <climits>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#ifndef MESOFRAC_PYTHON
#define MESOFRAC_PYTHON "python3"
#endif

namespace mesofrac::app {

std::string scriptPath(const std::string& name) {
  char exe[PATH_MAX];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  if (n <= 0) throw std::runtime_error("cannot locate the mesofrac executable");
  exe[n] = '\0';
  std::string dir(exe);
  dir = dir.substr(0, dir.find_last_of('/'));
  const std::string path = dir + "/../share/mesofrac/scripts/" + name;
  if (!std::ifstream(path)) throw std::runtime_error("the plot script '" + path + "' is missing");
  return path;
}

int runScript(const std::string& name, const std::vector<std::string>& args) {
  const std::string script = scriptPath(name);
  std::vector<std::string> argv{MESOFRAC_PYTHON, script};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (auto& a : argv) cargs.push_back(a.data());
  cargs.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    ::execvp(cargs[0], cargs.data());
    ::_exit(127);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace mesofrac::app
