#pragma once
// A run of a study group that throws on some of its ranks only leaves the others inside one of the
// run's collective calls, waiting for ever: on a cluster, a hang that burns the whole allocation.
// The ranks that caught an error meet on a barrier of their own (on a duplicate of the group's
// communicator, so it matches nothing the run does); when every rank of the group arrives the error
// is the group's, and the item is recorded as failed. A rank left alone there aborts the study, which
// is resumable: the items done are kept.
#include <mpi.h>

#include <string>

namespace mesofrac::study {

/// How long the ranks that caught an error wait for the rest of their group. The collective errors
/// of a run (input errors, the errors of rank 0's solves sent to every rank) reach all ranks at the
/// same call, within milliseconds of each other.
inline constexpr double kGroupErrorWaitSeconds = 30;

/// Called by a rank that caught `what` running `item`; collective over the ranks of `errorComm` that
/// call it. Returns when every rank of the group has called it within `waitSeconds`; otherwise prints one
/// line naming the item, the rank and the error, and aborts MPI_COMM_WORLD.
void agreeOnGroupError(MPI_Comm errorComm, const std::string& item, const std::string& what,
                       double waitSeconds = kGroupErrorWaitSeconds);

}  // namespace mesofrac::study
