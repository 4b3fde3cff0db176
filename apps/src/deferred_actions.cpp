#include "deferred_actions.hpp"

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
    const int s = a();
    if (status == 0) status = s;
  }
  actions().clear();
  return status;
}

}  // namespace mesofrac::app
