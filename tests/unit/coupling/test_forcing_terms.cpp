// The inexact Newton tolerances: the two columns' allowances add up to exactly the forcing times
// the balance tolerance of the applied load, each is capped at 1 %, and a load column solved for
// an estimate of dl that was too small is found too loose.
#include <gtest/gtest.h>

#include "forcing_terms.hpp"

using mesofrac::coupling::ForcingTerms;

namespace {
constexpr double kForcing = 0.1, kTolerance = 1e-4, kApplied = 2500.0, kLoadNorm = 1.0;

// The bound on the direction's linear residual r_b + dl r_a that the two tolerances give.
double residualBound(const ForcingTerms& f, double relativeOutOfBalance, double dl) {
  return f.residualColumn(relativeOutOfBalance) * relativeOutOfBalance * kApplied + std::fabs(dl) * f.loadColumn(dl) * kLoadNorm;
}
}  // namespace

TEST(ForcingTerms, BothColumnsTogetherAllowTheForcingTimesTheTolerance) {
  const ForcingTerms f(kForcing, kTolerance, kApplied, kLoadNorm);
  for (double relative : {0.3, 1e-2, 2e-3})
    for (double dl : {-400.0, 25.0, 3.0}) {
      ASSERT_LT(f.residualColumn(relative), ForcingTerms::kLoosest);
      ASSERT_LT(f.loadColumn(dl), ForcingTerms::kLoosest);
      EXPECT_NEAR(residualBound(f, relative, dl), kForcing * kTolerance * kApplied, 1e-12 * kApplied)
          << "out-of-balance " << relative << ", dl " << dl;
    }
  // The residual column alone: forcing x tolerance / (2 x the relative out-of-balance).
  EXPECT_DOUBLE_EQ(f.residualColumn(1e-2), 0.5 * kForcing * kTolerance / 1e-2);
}

TEST(ForcingTerms, ColumnsCloseToEquilibriumOrWithoutLoadChangeAreCappedAtOnePercent) {
  const ForcingTerms f(kForcing, kTolerance, kApplied, kLoadNorm);
  EXPECT_DOUBLE_EQ(f.residualColumn(2e-4), ForcingTerms::kLoosest);  // 0.5 x 0.1 x 1e-4 / 2e-4 = 2.5e-2
  EXPECT_DOUBLE_EQ(f.loadColumn(0.0), ForcingTerms::kLoosest);       // load control at its target: a unused
  EXPECT_DOUBLE_EQ(f.loadColumn(1e-3), ForcingTerms::kLoosest);
  EXPECT_DOUBLE_EQ(f.residualColumn(0.0), ForcingTerms::kLoosest);
}

TEST(ForcingTerms, LoadColumnSolvedForATooSmallEstimateIsTooLoose) {
  const ForcingTerms f(kForcing, kTolerance, kApplied, kLoadNorm);
  const double dl = 50.0;
  EXPECT_TRUE(f.tooLoose(f.loadColumn(dl / 10), dl));   // 10x too loose
  EXPECT_TRUE(f.tooLoose(f.loadColumn(dl / 3), dl));
  EXPECT_FALSE(f.tooLoose(f.loadColumn(dl / 1.5), dl));  // within the factor 2
  EXPECT_FALSE(f.tooLoose(f.loadColumn(dl), dl));
  EXPECT_FALSE(f.tooLoose(f.loadColumn(-3 * dl), dl));  // tighter than needed
  EXPECT_TRUE(f.tooLoose(f.loadColumn(0.0), dl));         // an estimate of no load change
}
