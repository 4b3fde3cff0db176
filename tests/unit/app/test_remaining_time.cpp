// The "left:" estimate of the progress line: the mean rate since the peak, or the recent rate when the tail
// slows down.
#include <gtest/gtest.h>

#include "remaining_time.hpp"

using mesofrac::app::LoadTime;
using mesofrac::app::remainingSeconds;

namespace {

// A history that starts at the peak (t = 0) and then falls by the given (seconds, load drop) steps.
std::vector<LoadTime> fallFrom(double peak, const std::vector<std::pair<int, LoadTime>>& stretches) {
  std::vector<LoadTime> h{{0.0, peak}};
  for (const auto& [count, step] : stretches)
    for (int i = 0; i < count; ++i) h.push_back({h.back().seconds + step.seconds, h.back().load - step.load});
  return h;
}

}  // namespace

TEST(RemainingTime, NoEstimateBeforeThePeakOrJustPastIt) {
  EXPECT_FALSE(remainingSeconds({{0, 500}, {10, 1000}}, 1000, 10, 0.3)) << "at the peak";
  // 5 % of the way from 1000 N to the stop at 300 N is 35 N.
  EXPECT_FALSE(remainingSeconds(fallFrom(1000, {{3, {60, 10}}}), 1000, 0, 0.3)) << "30 N below the peak";
  EXPECT_TRUE(remainingSeconds(fallFrom(1000, {{4, {60, 10}}}), 1000, 0, 0.3)) << "40 N below the peak";
}

TEST(RemainingTime, ConstantRateGivesTheExactTime) {
  // 10 N per minute: from 800 N to 300 N takes 50 minutes.
  const auto left = remainingSeconds(fallFrom(1000, {{20, {60, 10}}}), 1000, 0, 0.3);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, 3000.0, 1e-9);
}

TEST(RemainingTime, ASlowingTailIsJudgedByItsRecentRate) {
  // 40 fast steps (40 N a minute), then 20 slow ones (10 N in 10 minutes): the last quarter (15 steps) is slow.
  const auto h = fallFrom(5000, {{40, {60, 40}}, {20, {600, 10}}});
  const auto left = remainingSeconds(h, 5000, 0, 0.3);
  ASSERT_TRUE(left);
  const double toGo = h.back().load - 1500;  // 1700 N
  EXPECT_NEAR(*left, toGo / 10 * 600, 1e-6);  // 102,000 s; the mean rate since the peak says 13,600 s
  EXPECT_GT(*left, 7 * h.back().seconds * toGo / (5000 - h.back().load));
}

TEST(RemainingTime, ASpeedingTailKeepsTheMeanRate) {
  const auto h = fallFrom(5000, {{20, {600, 10}}, {40, {60, 40}}});
  const auto left = remainingSeconds(h, 5000, 0, 0.3);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, h.back().seconds * (h.back().load - 1500) / (5000 - h.back().load), 1e-6);
}

TEST(RemainingTime, AReloadingWindowFallsBackToTheMeanRate) {
  // Falls, then the last 8 steps reload (an unloading-reloading loop, as on Ca's softening branch).
  auto h = fallFrom(2000, {{30, {60, 20}}});
  for (int i = 0; i < 8; ++i) h.push_back({h.back().seconds + 60, h.back().load + 5});
  const auto left = remainingSeconds(h, 2000, 0, 0.3);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, h.back().seconds * (h.back().load - 600) / (2000 - h.back().load), 1e-6);
}

TEST(RemainingTime, TheTimeOfThePeakCounts) {
  // The same fall, 1 h after the start: the rows before the peak do not enter.
  std::vector<LoadTime> h{{100, 400}, {3600, 1000}};
  for (int i = 1; i <= 20; ++i) h.push_back({3600 + 60.0 * i, 1000 - 10.0 * i});
  const auto left = remainingSeconds(h, 1000, 3600, 0.3);
  ASSERT_TRUE(left);
  EXPECT_NEAR(*left, 3000.0, 1e-9);
}

TEST(RemainingTime, BelowTheStopLevelNothingIsLeft) {
  const auto left = remainingSeconds(fallFrom(1000, {{10, {60, 75}}}), 1000, 0, 0.3);
  ASSERT_TRUE(left);
  EXPECT_EQ(*left, 0.0);
}
