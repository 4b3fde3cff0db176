#include <gtest/gtest.h>

#include <cmath>

#include "mesofrac/stochastic/random_engine.hpp"
#include "mesofrac/stochastic/standard_normal.hpp"

namespace sn = mesofrac::stochastic::standard_normal;

TEST(StandardNormal, KnownValues) {
  EXPECT_NEAR(sn::cdf(0), 0.5, 1e-16);
  EXPECT_NEAR(sn::cdf(1.959963984540054), 0.975, 1e-15);
  EXPECT_NEAR(sn::quantile(0.975), 1.959963984540054, 1e-14);
  EXPECT_NEAR(sn::quantile(1e-10), -6.361340902404056, 1e-12);
  EXPECT_NEAR(sn::pdf(0), 0.3989422804014327, 1e-16);
  EXPECT_TRUE(std::isinf(sn::quantile(0.0)));
}

TEST(StandardNormal, QuantileInvertsCdfOverTheWholeRange) {
  for (double z = -37; z <= 0; z += 0.01) EXPECT_NEAR(sn::quantile(sn::cdf(z)), z, 1e-13 * std::max(1.0, std::fabs(z)));
  for (double z = 0; z <= 8; z += 0.01) EXPECT_NEAR(-sn::quantile(sn::survival(z)), z, 1e-13 * std::max(1.0, z));
}

TEST(RandomEngine, SameSeedSameNumbersAndUniformPermutation) {
  mesofrac::stochastic::RandomEngine a(42), b(42);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.uniformOpen(), b.uniformOpen());
  // Every position of a permutation of 4 is equally likely: chi-square over 4 x 4 cells.
  mesofrac::stochastic::RandomEngine e(7);
  const int draws = 40000;
  int counts[4][4] = {};
  for (int t = 0; t < draws; ++t) {
    const auto p = e.permutation(4);
    for (int i = 0; i < 4; ++i) ++counts[i][p[static_cast<std::size_t>(i)]];
  }
  double chi2 = 0;
  const double expected = draws / 4.0;
  for (auto& row : counts)
    for (int c : row) chi2 += (c - expected) * (c - expected) / expected;
  // 9 degrees of freedom (rows and columns both sum to the draws); 99.9 % quantile is 27.88.
  EXPECT_LT(chi2, 27.88);
}
