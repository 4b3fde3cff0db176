// The step-size rule of a run: cut-backs down to the minimum, growth up to the maximum, and the
// switch to energy release control with its own increment, growth cap and minimum.
#include <gtest/gtest.h>

#include "step_size_rule.hpp"

using mesofrac::app::StepSizeRule;

TEST(StepSizeRule, ControlIncrementHalvesToItsMinimumAndGrowsToItsMaximum) {
  StepSizeRule rule(4e-6, 1e-6, 1e-5, 20, false);
  EXPECT_TRUE(rule.cutBack());  // 2e-6
  EXPECT_TRUE(rule.cutBack());  // 1e-6: still allowed
  EXPECT_DOUBLE_EQ(rule.increment(), 1e-6);
  EXPECT_FALSE(rule.cutBack());  // 5e-7 < minimum
  rule.restore({4e-6, false, 0, 0});
  rule.grow(25, 4e-6);  // slow step: unchanged
  EXPECT_DOUBLE_EQ(rule.increment(), 4e-6);
  rule.grow(5, 4e-6);
  EXPECT_DOUBLE_EQ(rule.increment(), 6e-6);
  rule.grow(5, 6e-6);
  EXPECT_DOUBLE_EQ(rule.increment(), 9e-6);
  rule.grow(5, 9e-6);
  EXPECT_DOUBLE_EQ(rule.increment(), 1e-5);  // capped
  EXPECT_FALSE(rule.switchToEnergyRelease(1e-3)) << "not allowed by the input";
  EXPECT_FALSE(rule.energyRelease());
}

TEST(StepSizeRule, EnergyReleaseStartsAtTheLastDissipationAndKeepsTheControlStepBelowTheMaximum) {
  StepSizeRule rule(2e-6, 1e-9, 1e-5, 20, true);
  EXPECT_FALSE(rule.switchToEnergyRelease(0.0)) << "nothing dissipated yet";
  ASSERT_TRUE(rule.switchToEnergyRelease(2e-3));
  EXPECT_FALSE(rule.switchToEnergyRelease(5e-3)) << "already on";
  EXPECT_TRUE(rule.energyRelease());
  EXPECT_DOUBLE_EQ(rule.increment(), 2e-3);
  EXPECT_DOUBLE_EQ(rule.state().minimumDissipation, 2e-3 * 1e-9 / 1e-5);
  EXPECT_DOUBLE_EQ(rule.state().increment, 2e-6) << "the control increment is kept";
  rule.grow(5, 2e-6);  // easy, and the control moved little
  EXPECT_DOUBLE_EQ(rule.increment(), 3e-3);
  rule.grow(30, -4e-5);  // the CMOD went back by 4x the maximum: a quarter
  EXPECT_DOUBLE_EQ(rule.increment(), 7.5e-4);
  int halvings = 0;
  while (rule.cutBack()) ++halvings;
  EXPECT_EQ(halvings, 11);  // 7.5e-4 / 2^11 = 3.7e-7 >= 2e-7; / 2^12 below
  EXPECT_NE(rule.minimumText().find("mJ"), std::string::npos);
}
