#pragma once
// The communicator a command runs on, with the few collective helpers the commands need.
#include <mpi.h>

#include <string>
#include <vector>

namespace mesofrac::app {

struct MpiContext {
  MPI_Comm comm = MPI_COMM_WORLD;
  int rank = 0;
  int size = 1;

  static MpiContext world();
  bool root() const { return rank == 0; }
  /// Sends `text` from rank 0 to every rank.
  void broadcast(std::string& text) const;
  /// Logical OR of a flag over the ranks.
  bool any(bool flag) const;
};

}  // namespace mesofrac::app
