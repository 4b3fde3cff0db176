#pragma once
// The study's items handed out as the groups become free: a counter on world rank 0 that each group's
// first rank increments atomically (MPI one-sided, passive target) to take the next item of the list,
// largest first. A static split by estimated cost left a group idle for a third of the study when
// the estimate was poor (the unnotched beams' gauge-controlled runs take three to four times those of
// the notched beams of the same band). Which group runs an item changes nothing in its result.
#include <mpi.h>

#include <cstddef>

namespace mesofrac::study {

class SharedItemQueue {
 public:
  /// Collective over `world`. `count` items (indices 0..count-1 of the caller's list), `totalCost` their cost.
  SharedItemQueue(MPI_Comm world, std::size_t count, double totalCost);
  /// Collective over `world` (frees the window).
  ~SharedItemQueue();
  SharedItemQueue(const SharedItemQueue&) = delete;
  SharedItemQueue& operator=(const SharedItemQueue&) = delete;

  /// Collective over `group`: the list index of the group's next item, or `count` when none is left.
  std::size_t take(MPI_Comm group);

  struct Progress {
    std::size_t finished = 0;  // items finished by every group, this one included
    double costLeft = 0;       // the cost of the items not finished (taken or not)
    double costDone = 0;
    double secondsDone = 0;    // the run time the finished items report (a resumed item's includes its earlier part)

    /// The wall time left for `groups` groups working side by side, at the run time per unit cost the
    /// finished items report. Not the elapsed time per cost done: an item resumed from its checkpoint
    /// finishes in a fraction of its cost's time, and after a restart that estimate came out ~7 min
    /// for 18 items of ~25 min each. The items under way are counted as not started.
    double secondsLeft(int groups) const;
  };
  /// Called by a group's first rank when it finished an item of cost `cost` that reports `seconds` of run time.
  Progress finished(double cost, double seconds);

 private:
  MPI_Win window_;  // on world rank 0: the next item, the items finished (long long), the cost and seconds done (double)
  std::size_t count_;
  double totalCost_;
};

}  // namespace mesofrac::study
