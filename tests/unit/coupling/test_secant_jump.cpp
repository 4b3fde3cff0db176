// The secant test of an energy release step, on the numbers of Hoover Ce with a D/2 band (doc/validation.md):
// its kept softening steps pass, its four steps down the secant are refused, and what the test
// must leave alone (rising loads, small changes, the switch off) is left alone.
#include <gtest/gtest.h>

#include "secant_jump_test.hpp"

using mesofrac::coupling::isSecantJump;
using mesofrac::coupling::secantRatio;

TEST(SecantJump, SofteningStepsPass) {
  // Ce step 80 -> 81: 2992.2 -> 2907.2 N, 2.480 mJ dissipated, elastic energy 63.457 mJ before.
  EXPECT_NEAR(secantRatio(2992.2, 2907.2, 2.480e-3, 63.457e-3), 0.727, 0.005);
  EXPECT_FALSE(isSecantJump(2992.2, 2907.2, 2.480e-3, 63.457e-3, 20));
  // A drop at a fixed displacement releases as much elastic energy as it dissipates: r = 1 for any size.
  const double p0 = 1000, u0 = 1e-4, e0 = 0.5 * p0 * u0, p1 = 600;
  const double dissipated = 0.5 * u0 * u0 * (p0 / u0 - p1 / u0);
  EXPECT_NEAR(secantRatio(p0, p1, dissipated, e0), 1.0, 1e-12);
  EXPECT_FALSE(isSecantJump(p0, p1, dissipated, e0, 20));
}

TEST(SecantJump, StepsDownTheSecantAreRefused) {
  // Ce step 83 -> 84: 2881.4 -> 2591.0 N for 0.010 mJ; step 86 -> 87: 2075.4 -> 1447.0 N for 0.013 mJ.
  EXPECT_GT(secantRatio(2881.4, 2591.0, 1.0e-5, 62.012e-3), 500);
  EXPECT_TRUE(isSecantJump(2881.4, 2591.0, 1.0e-5, 62.012e-3, 20));
  EXPECT_TRUE(isSecantJump(2075.4, 1447.0, 1.3e-5, 32.241e-3, 20));
  // A snap-back in which the displacement falls as well dissipates less per load drop, but it does dissipate:
  // P 1 -> 0.84, u 1 -> 0.911 (Be's snap-back over many steps) gives r = 0.16 / 0.071 = 2.25.
  EXPECT_NEAR(secantRatio(1.0, 0.84, 0.911 - 0.84, 1.0), 2.25, 0.01);
  EXPECT_FALSE(isSecantJump(1.0, 0.84, 0.911 - 0.84, 1.0, 20));
}

TEST(SecantJump, RisingLoadsSmallChangesAndTheSwitchOffAreLeftAlone) {
  // Before the peak the load rises by much more than the dissipation: that is the branch.
  EXPECT_FALSE(isSecantJump(5000, 5200, 1e-7, 0.05, 20));
  // Within 1 % the Newton tolerance alone could give any ratio.
  EXPECT_FALSE(isSecantJump(2881.4, 2860.0, 1e-9, 62e-3, 20));
  EXPECT_TRUE(isSecantJump(2881.4, 2850.0, 1e-9, 62e-3, 20));
  EXPECT_FALSE(isSecantJump(2881.4, 2591.0, 1.0e-5, 62.012e-3, 0)) << "0: never";
  EXPECT_FALSE(isSecantJump(2881.4, 2591.0, 0.0, 62.012e-3, 20)) << "no prescribed dissipation: not energy release";
}
