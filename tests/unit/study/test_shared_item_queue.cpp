// The study's shared queue (study/src/shared_item_queue.hpp), on 1, 2 and 3 ranks: every item is taken
// exactly once, a busy group takes fewer, a group of several ranks sees one sequence, the progress counts
// add up.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <numeric>
#include <thread>
#include <vector>

#include "shared_item_queue.hpp"

namespace {

using mesofrac::study::SharedItemQueue;

int rankOf(MPI_Comm c) {
  int r = 0;
  MPI_Comm_rank(c, &r);
  return r;
}
int sizeOf(MPI_Comm c) {
  int s = 0;
  MPI_Comm_size(c, &s);
  return s;
}

TEST(SharedItemQueue, EveryItemOnceAndTheBusyGroupTakesFewer) {
  const std::size_t count = 24;
  std::vector<long long> taken;
  std::size_t lastFinished = 0;
  {
    SharedItemQueue queue(MPI_COMM_WORLD, count, 2.0 * count);
    for (std::size_t k = queue.take(MPI_COMM_SELF); k < count; k = queue.take(MPI_COMM_SELF)) {
      taken.push_back(static_cast<long long>(k));
      // Rank 0 is the slow group: the others should take most items.
      std::this_thread::sleep_for(std::chrono::milliseconds(rankOf(MPI_COMM_WORLD) == 0 ? 40 : 2));
      const SharedItemQueue::Progress p = queue.finished(2.0, 3.0);
      EXPECT_GE(p.finished, 1u);
      EXPECT_LE(p.finished, count);
      EXPECT_DOUBLE_EQ(p.costDone + p.costLeft, 2.0 * count);
      EXPECT_DOUBLE_EQ(p.costDone, 2.0 * p.finished);
      EXPECT_DOUBLE_EQ(p.secondsDone, 3.0 * p.finished);
      // 1.5 s per unit cost, the cost left shared by the ranks (one group each).
      EXPECT_DOUBLE_EQ(p.secondsLeft(sizeOf(MPI_COMM_WORLD)), 1.5 * p.costLeft / sizeOf(MPI_COMM_WORLD));
      lastFinished = std::max(lastFinished, p.finished);
    }
    // After the end of the list every further take says so again.
    EXPECT_EQ(queue.take(MPI_COMM_SELF), count);
  }
  const int size = sizeOf(MPI_COMM_WORLD);
  int mine = static_cast<int>(taken.size());
  std::vector<int> counts(size);
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  std::vector<int> offsets(size, 0);
  std::partial_sum(counts.begin(), counts.end() - 1, offsets.begin() + 1);
  std::vector<long long> all(static_cast<std::size_t>(std::accumulate(counts.begin(), counts.end(), 0)));
  MPI_Allgatherv(taken.data(), mine, MPI_LONG_LONG, all.data(), counts.data(), offsets.data(), MPI_LONG_LONG, MPI_COMM_WORLD);
  std::sort(all.begin(), all.end());
  std::vector<long long> expected(count);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(all, expected);  // each item exactly once
  unsigned long long mineLast = lastFinished, largest = 0;
  MPI_Allreduce(&mineLast, &largest, 1, MPI_UNSIGNED_LONG_LONG, MPI_MAX, MPI_COMM_WORLD);
  EXPECT_EQ(largest, count);  // the last item finished is the count-th
  if (size > 1) {
    EXPECT_LT(counts[0], counts[1]);  // the busy group took fewer
  }
  std::vector<long long> ascending(taken);
  std::sort(ascending.begin(), ascending.end());
  EXPECT_EQ(taken, ascending);  // each group's items in list order (largest first)
}

TEST(SharedItemQueue, AGroupOfSeveralRanksSeesOneSequence) {
  // All ranks in one group: the group's first rank takes, every rank gets the same index.
  const std::size_t count = 5;
  SharedItemQueue queue(MPI_COMM_WORLD, count, 5.0);
  std::vector<long long> seen;
  for (std::size_t k = queue.take(MPI_COMM_WORLD); k < count; k = queue.take(MPI_COMM_WORLD)) seen.push_back(static_cast<long long>(k));
  std::vector<long long> expected(count);
  std::iota(expected.begin(), expected.end(), 0);
  EXPECT_EQ(seen, expected);
}

TEST(SharedItemQueue, AnEmptyList) {
  SharedItemQueue queue(MPI_COMM_WORLD, 0, 0.0);
  EXPECT_EQ(queue.take(MPI_COMM_SELF), 0u);
}

}  // namespace
