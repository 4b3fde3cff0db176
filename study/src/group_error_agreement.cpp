#include "group_error_agreement.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "mesofrac/core/stopwatch.hpp"

namespace mesofrac::study {

void agreeOnGroupError(MPI_Comm errorComm, const std::string& item, const std::string& what, double waitSeconds) {
  int size = 1, rank = 0;
  MPI_Comm_size(errorComm, &size);
  MPI_Comm_rank(errorComm, &rank);
  if (size == 1) return;
  MPI_Request request;
  MPI_Ibarrier(errorComm, &request);
  const core::Stopwatch clock;
  for (;;) {
    int arrived = 0;
    MPI_Test(&request, &arrived, MPI_STATUS_IGNORE);
    if (arrived) return;
    if (clock.seconds() > waitSeconds) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::fprintf(stderr,
               "mesofrac study: item %s failed on rank %d of its group alone (%s); the group's other ranks cannot leave the run: "
               "the study is aborted (the items done are kept: run it again to continue)\n",
               item.c_str(), rank, what.c_str());
  std::fflush(stderr);
  MPI_Abort(MPI_COMM_WORLD, 1);
}

}  // namespace mesofrac::study
