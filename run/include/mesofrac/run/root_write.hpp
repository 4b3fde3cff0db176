#pragma once
// Files are written by rank 0 alone; its failure (a full disk) must reach every rank, or the others
// would wait for ever in the next collective. writeOnRoot runs the write on rank 0 and throws the
// same error on every rank: io::OutputError when rank 0's was one (reported by rank 0; marked as
// every rank's when `comm` is the whole program), std::runtime_error otherwise.
#include <mpi.h>

#include <functional>

namespace mesofrac::run {

void writeOnRoot(MPI_Comm comm, const std::function<void()>& write);

}  // namespace mesofrac::run
