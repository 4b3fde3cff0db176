#include "shared_item_queue.hpp"

#include <algorithm>

namespace mesofrac::study {

namespace {
constexpr MPI_Aint kNext = 0, kFinished = 1, kCostDone = 2, kSecondsDone = 3;  // displacements in units of 8 bytes
}

SharedItemQueue::SharedItemQueue(MPI_Comm world, std::size_t count, double totalCost) : count_(count), totalCost_(totalCost) {
  int rank = 0;
  MPI_Comm_rank(world, &rank);
  const MPI_Aint bytes = rank == 0 ? 4 * 8 : 0;
  void* base = nullptr;
  MPI_Win_allocate(bytes, 8, MPI_INFO_NULL, world, &base, &window_);
  MPI_Win_lock_all(0, window_);
  if (rank == 0) {
    // All bits zero: 0 items taken and finished, the cost and seconds done 0.0 (IEEE 754).
    std::fill_n(static_cast<unsigned char*>(base), bytes, static_cast<unsigned char>(0));
    MPI_Win_sync(window_);  // the stores into the window before anyone takes an item
  }
  MPI_Barrier(world);
}

SharedItemQueue::~SharedItemQueue() {
  MPI_Win_unlock_all(window_);
  MPI_Win_free(&window_);
}

std::size_t SharedItemQueue::take(MPI_Comm group) {
  int rank = 0;
  MPI_Comm_rank(group, &rank);
  long long next = 0;
  if (rank == 0) {
    const long long one = 1;
    MPI_Fetch_and_op(&one, &next, MPI_LONG_LONG, 0, kNext, MPI_SUM, window_);
    MPI_Win_flush(0, window_);
  }
  MPI_Bcast(&next, 1, MPI_LONG_LONG, 0, group);
  return next < static_cast<long long>(count_) ? static_cast<std::size_t>(next) : count_;
}

SharedItemQueue::Progress SharedItemQueue::finished(double cost, double seconds) {
  const long long one = 1;
  long long before = 0;
  double costBefore = 0, secondsBefore = 0;
  MPI_Fetch_and_op(&one, &before, MPI_LONG_LONG, 0, kFinished, MPI_SUM, window_);
  MPI_Fetch_and_op(&cost, &costBefore, MPI_DOUBLE, 0, kCostDone, MPI_SUM, window_);
  MPI_Fetch_and_op(&seconds, &secondsBefore, MPI_DOUBLE, 0, kSecondsDone, MPI_SUM, window_);
  MPI_Win_flush(0, window_);
  Progress p;
  p.finished = static_cast<std::size_t>(before + 1);
  p.costDone = costBefore + cost;
  p.secondsDone = secondsBefore + seconds;
  p.costLeft = totalCost_ > p.costDone ? totalCost_ - p.costDone : 0.0;
  return p;
}

double SharedItemQueue::Progress::secondsLeft(int groups) const {
  if (costDone <= 0) return 0.0;
  return secondsDone / costDone * costLeft / std::max(1, groups);
}

}  // namespace mesofrac::study
