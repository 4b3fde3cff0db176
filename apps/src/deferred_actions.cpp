#include "deferred_actions.hpp"

#include <exception>
#include <iostream>
#include <vector>

namespace mesofrac::app {

namespace {
std::vector<std::function<int()>>& actions() {
  static std::vector<std::function<int()>> list;
  return list;
}
}  // namespace

void deferAfterFinalize(std::function<int()> action) { actions().push_back(std::move(action)); }

int runDeferredActions() {
  int status = 0;
  for (auto& a : actions()) {
    int s = 0;
    // They run after MPI_Finalize, outside main's handlers: an error (e.g. a missing plot script)
    // is reported here, not left to std::terminate.
    try {
      s = a();
    } catch (const std::exception& e) {
      std::cerr << "mesofrac: " << e.what() << "\n";
      s = 1;
    }
    if (status == 0) status = s;
  }
  actions().clear();
  return status;
}

}  // namespace mesofrac::app
