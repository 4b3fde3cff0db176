// Work that rank 0 does alone inside a collective operation: its error must reach every rank with
// its message (before, the other ranks waited for rank 0 in the next collective call for ever).
#include <gtest/gtest.h>
#include <mpi.h>

#include <stdexcept>
#include <string>

#include "root_errors.hpp"

using mesofrac::coupling::onRootForAll;

TEST(RootErrors, AnErrorOnRankZeroIsThrownOnEveryRankWithItsMessage) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  try {
    onRootForAll(MPI_COMM_WORLD, [] { throw std::runtime_error("sparse Cholesky: Tacho's factorization failed"); });
    ADD_FAILURE() << "rank " << rank << " did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "sparse Cholesky: Tacho's factorization failed") << "rank " << rank;
  }
  // The ranks are still in step: a collective call after the error completes.
  int sum = 1;
  MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  EXPECT_EQ(sum, size);
}

TEST(RootErrors, WorkRunsOnRankZeroAloneAndSuccessThrowsNothing) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  int ran = 0;
  EXPECT_NO_THROW(onRootForAll(MPI_COMM_WORLD, [&] { ran = 1; }));
  EXPECT_EQ(ran, rank == 0 ? 1 : 0);
}
