// The stall rule of the tangent's Newton attempts, on out-of-balance sequences taken from the tiny
// notched energy release beam (tests/app/run_energy_release.yaml, Solver/Verbose: true): the
// attempts that cycled to Tangent Iterations are caught early, the converging ones are left alone.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "stall_detector.hpp"

using mesofrac::coupling::StallDetector;

namespace {

// The iteration at which the detector first says "stalled", or -1.
int stalledAt(const std::vector<double>& sequence, int window) {
  StallDetector d(window);
  for (std::size_t i = 0; i < sequence.size(); ++i)
    if (d.record(static_cast<int>(i), sequence[i])) return static_cast<int>(i);
  return -1;
}

}  // namespace

TEST(StallDetector, CatchesATwoCycleOnceTheBestHasNotHalvedInTheWindow) {
  // Step 30 of the tiny beam: 20 Newton iterations flipping between 2.8 and 62.
  const std::vector<double> cycle{20, 23, 2.9, 64, 2.8, 62, 2.8, 62, 2.8, 62, 2.8, 62, 2.8, 62, 2.8, 62};
  // Best after 0..8 iterations: 2.8; after 0..2: 2.9. 2.8 > 0.5 x 2.9 at iteration 8 (not before:
  // at 6 and 7 the best is still below half of 20).
  EXPECT_EQ(stalledAt(cycle, 6), 8);
  EXPECT_EQ(stalledAt(cycle, 4), 6);
}

TEST(StallDetector, CatchesAWanderingAttemptWhoseCheckIterationValueIsBelowTheFirst) {
  // Step 26: after 6 iterations (30) below the value after the first (53), so the check iteration
  // misses it; the best after 8 iterations (4.1) is not below half of that after 2 (5.3).
  const std::vector<double> wander{120, 53, 5.3, 32, 4.1, 30, 7.1, 36, 4.9, 38, 7.9, 41, 4.3, 46, 9.8, 9.5, 55, 10, 55, 10, 11};
  EXPECT_EQ(stalledAt(wander, 6), 8);
}

TEST(StallDetector, LeavesConvergingTangentAttemptsAlone) {
  const std::vector<std::vector<double>> converging{
      {3.7, 200, 140, 2.3, 9.5e-3},                 // step 11: up by 50x before converging
      {28, 110, 3.1, 0.88, 4.0, 0.12},              // step 12
      {360, 150, 16, 0.68, 7.3e-5},                 // step 3
      {1.0, 1e-2, 1e-4, 1e-8, 1e-16, 1e-30, 1e-60}  // quadratic, far below the tolerance
  };
  for (const auto& s : converging) EXPECT_EQ(stalledAt(s, 4), -1);
}

TEST(StallDetector, GivesUpAnAttemptThatWandersLongBeforeConverging) {
  // Step 28 converged after 15 iterations (and was then refused for its damage jump): the price of
  // the rule is that such an attempt is given up (at 8 with a window of 6).
  const std::vector<double> late{18, 33, 6.2, 6.4, 51, 8.3, 9.7, 840, 630, 73, 100, 95, 42, 7.6, 0.38, 0.017};
  EXPECT_EQ(stalledAt(late, 6), 8);
  EXPECT_EQ(stalledAt(late, 12), -1);
}

TEST(StallDetector, ReportsTheTwoBestValuesAndTreatsNanAsNoProgress) {
  StallDetector d(2);
  EXPECT_FALSE(d.record(0, 10));
  EXPECT_FALSE(d.record(1, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(d.best(), 10);
  EXPECT_TRUE(d.record(2, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(d.iterations(), 2);
  EXPECT_EQ(d.bestBeforeWindow(), 10);
  // A repeated iteration replaces its value.
  EXPECT_FALSE(d.record(2, 4));
  EXPECT_EQ(d.best(), 4);
  EXPECT_FALSE(d.stalled());
}

TEST(StallDetector, WindowZeroNeverStalls) {
  StallDetector d(0);
  for (int i = 0; i < 50; ++i) EXPECT_FALSE(d.record(i, 1.0));
}
