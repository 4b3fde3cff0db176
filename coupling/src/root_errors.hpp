#pragma once
// Work that rank 0 does alone inside a collective operation (the direct and the root Krylov
// solves): an error there must reach every rank, or the others wait for rank 0 in the next
// collective call for ever.
#include <mpi.h>

#include <exception>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

/// Runs `work` on rank 0; an exception it throws is thrown again, with its message, on every rank. Collective.
template <class Work>
void onRootForAll(MPI_Comm comm, Work&& work) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string error;
  if (rank == 0) {
    try {
      work();
    } catch (const std::exception& e) {
      error = e.what();
      if (error.empty()) error = "an error without a message on rank 0";
    }
  }
  int length = static_cast<int>(error.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length == 0) return;
  error.resize(static_cast<std::size_t>(length));
  MPI_Bcast(error.data(), length, MPI_CHAR, 0, comm);
  throw std::runtime_error(error);
}

}  // namespace mesofrac::coupling
