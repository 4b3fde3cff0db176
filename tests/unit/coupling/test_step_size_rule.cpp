// The step-size rule of a run: cut-backs down to the minimum, growth up to the maximum, and the
// switch to energy release control with its own increment, growth cap and minimum.
#include <gtest/gtest.h>

#include "mesofrac/coupling/step_size_rule.hpp"

using mesofrac::coupling::StepSizeRule;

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

TEST(StepSizeRule, ControlFallbackClampsItsIncrementAndEnergyReleaseStartsAnewAfterIt) {
  StepSizeRule rule(2e-6, 1e-9, 1e-5, 20, true);
  ASSERT_TRUE(rule.switchToEnergyRelease(2e-3));
  rule.fallBackToControl(3e-5);
  EXPECT_FALSE(rule.energyRelease());
  EXPECT_DOUBLE_EQ(rule.increment(), 1e-5) << "bounded by the maximum increment";
  rule.fallBackToControl(1e-12);
  EXPECT_DOUBLE_EQ(rule.increment(), 1e-9) << "and by the minimum";
  rule.fallBackToControl(4e-7);
  EXPECT_DOUBLE_EQ(rule.increment(), 4e-7);
  EXPECT_TRUE(rule.cutBack());  // cut back as a control increment
  EXPECT_DOUBLE_EQ(rule.increment(), 2e-7);
  EXPECT_NE(rule.minimumText().find("(1e-09)"), std::string::npos) << rule.minimumText();
  ASSERT_TRUE(rule.switchToEnergyRelease(5e-5)) << "energy release again after the step under the control";
  EXPECT_DOUBLE_EQ(rule.increment(), 5e-5);
  EXPECT_DOUBLE_EQ(rule.state().minimumDissipation, 5e-5 * 1e-9 / 1e-5) << "its minimum from the new first increment";
}

TEST(StepSizeRule, DamageTargetBoundsGrowthAndScalesRefusedSteps) {
  StepSizeRule rule(4e-6, 1e-7, 1e-5, 20, true, 0.8);
  rule.grow(5, 4e-6, 0.4);  // far below the target: the usual 1.5
  EXPECT_DOUBLE_EQ(rule.increment(), 6e-6);
  rule.grow(5, 6e-6, 0.6);  // 0.8 / 0.6 < 1.5
  EXPECT_DOUBLE_EQ(rule.increment(), 8e-6);
  rule.grow(30, 8e-6, 1.0);  // slow and at the limit: shrinks to the target
  EXPECT_DOUBLE_EQ(rule.increment(), 6.4e-6);
  EXPECT_TRUE(rule.cutBack(1.6));  // refused at 1.6 x the limit: 0.8 / 1.6
  EXPECT_DOUBLE_EQ(rule.increment(), 3.2e-6);
  EXPECT_TRUE(rule.cutBack(1.25));  // barely over: 0.64, more than half
  EXPECT_DOUBLE_EQ(rule.increment(), 3.2e-6 * 0.64);
  EXPECT_TRUE(rule.cutBack(10));  // far over: at least 0.25
  EXPECT_DOUBLE_EQ(rule.increment(), 3.2e-6 * 0.64 * 0.25);
  EXPECT_TRUE(rule.cutBack(0));  // not a damage refusal: half
  EXPECT_DOUBLE_EQ(rule.increment(), 3.2e-6 * 0.64 * 0.25 * 0.5);
  // Under energy release control the dissipation increment follows the same target.
  ASSERT_TRUE(rule.switchToEnergyRelease(1e-3));
  rule.grow(5, 1e-7, 2.0);
  EXPECT_DOUBLE_EQ(rule.increment(), 4e-4);
}

TEST(StepSizeRule, WithoutDamageTargetTheDamageIsIgnored) {
  StepSizeRule rule(4e-6, 1e-7, 1e-5, 20, false);
  rule.grow(5, 4e-6, 0.99);
  EXPECT_DOUBLE_EQ(rule.increment(), 6e-6);
  EXPECT_TRUE(rule.cutBack(3.0));
  EXPECT_DOUBLE_EQ(rule.increment(), 3e-6);
}
