#pragma once
// Work that must run after MPI_Finalize (forking a Python plot process from an MPI process is
// unsafe with some transports). Each action returns an exit status; the first non-zero one wins.
#include <functional>

namespace mesofrac::app {

void deferAfterFinalize(std::function<int()> action);
/// Runs and clears the deferred actions; returns the first non-zero status, else 0.
int runDeferredActions();

}  // namespace mesofrac::app
