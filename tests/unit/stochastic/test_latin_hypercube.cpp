#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"
#include "mesofrac/stochastic/latin_hypercube.hpp"

using namespace mesofrac::stochastic;

TEST(LatinHypercube, MeanRuleForTheNormal) {
  // N = 24 LHS-mean: exact mean, (1/N) sum x^2 = 0.98676.
  RandomEngine engine(1);
  const StandardNormalDistribution n;
  const auto v = stratumValues(n, 24, StratumRule::Mean, engine);
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / 24;
  double m2 = 0;
  for (double x : v) m2 += x * x / 24;
  EXPECT_LT(std::fabs(mean), 1e-14);
  EXPECT_NEAR(m2, 0.98676, 1e-5);
  const auto median = stratumValues(n, 24, StratumRule::Median, engine);
  double m2Median = 0;
  for (double x : median) m2Median += x * x / 24;
  EXPECT_NEAR(m2Median, 0.94855, 1e-5);
}

TEST(LatinHypercube, MeanRuleIsExactForASkewedMarginal) {
  const auto gw = GraftedGaussWeibull::fromGaussianCore(1.0, 0.15, 24, 1e-3);
  RandomEngine engine(1);
  const auto v = stratumValues(gw, 24, StratumRule::Mean, engine);
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / 24;
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean) / 24;
  EXPECT_NEAR(mean / gw.mean() - 1, 0, 1e-9);
  EXPECT_NEAR(std::sqrt(var) / gw.standardDeviation(), 0.9940, 1e-4);
  // Each value lies in its own stratum.
  for (int i = 0; i < 24; ++i) {
    EXPECT_GT(gw.cdf(v[static_cast<std::size_t>(i)]), i / 24.0);
    EXPECT_LT(gw.cdf(v[static_cast<std::size_t>(i)]), (i + 1) / 24.0);
  }
}

TEST(LatinHypercube, EveryColumnHasOneValuePerStratum) {
  RandomEngine engine(5);
  const StandardNormalDistribution n;
  for (auto rule : {StratumRule::Random, StratumRule::Median, StratumRule::Mean}) {
    const Eigen::MatrixXd design = latinHypercubeSample({&n}, 30, 7, rule, engine);
    for (int k = 0; k < 7; ++k) {
      std::vector<int> hits(30, 0);
      for (int i = 0; i < 30; ++i) ++hits[static_cast<std::size_t>(std::floor(n.cdf(design(i, k)) * 30))];
      for (int h : hits) EXPECT_EQ(h, 1);
    }
  }
}

TEST(LatinHypercube, RandomRuleHasUnbiasedVariance) {
  // E[(1/N) sum x^2] = 1 for LHS-random; 400 designs of N = 24 give a standard error of about
  // 0.0015 (measured spread of the per-design mean square is below 0.03): test at 5 sigma.
  RandomEngine engine(11);
  const StandardNormalDistribution n;
  double sum = 0, sumSq = 0;
  const int designs = 400;
  for (int t = 0; t < designs; ++t) {
    const auto v = stratumValues(n, 24, StratumRule::Random, engine);
    double m2 = 0;
    for (double x : v) m2 += x * x / 24;
    sum += m2;
    sumSq += m2 * m2;
  }
  const double mean = sum / designs;
  const double se = std::sqrt((sumSq / designs - mean * mean) / designs);
  EXPECT_NEAR(mean, 1.0, 5 * se);
}
