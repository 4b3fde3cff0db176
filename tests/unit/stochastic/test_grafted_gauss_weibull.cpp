#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesofrac/stochastic/random_engine.hpp"

#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"
#include "mesofrac/stochastic/gauss_quadrature.hpp"

using mesofrac::stochastic::GraftedGaussWeibull;

namespace {
GraftedGaussWeibull evsb() { return GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25); }

// Reference moments by brute-force quadrature of the density (independent of the closed forms).
void numericMoments(const GraftedGaussWeibull& d, double& mass, double& mean, double& var) {
  std::vector<double> x, w;
  mesofrac::stochastic::compositeRule(
      mesofrac::stochastic::panelBoundaries(0, d.gaussianMean() + 12 * d.gaussianStdDev(), {d.graftPoint()}, 0.01),
      20, x, w);
  double m0 = 0, m1 = 0, m2 = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double p = d.pdf(x[i]) * w[i];
    m0 += p;
    m1 += p * x[i];
    m2 += p * x[i] * x[i];
  }
  mass = m0;
  mean = m1;
  var = m2 - m1 * m1;
}
}  // namespace

TEST(GraftedGaussWeibull, Evsb2015ParameterSet) {
  const auto d = evsb();
  EXPECT_NEAR(d.gaussianMean(), 1.0, 2e-3);
  EXPECT_NEAR(d.mean(), 1.0, 5e-3);
  EXPECT_NEAR(d.standardDeviation() / d.mean(), 0.25, 5e-3);
  EXPECT_NEAR(d.cdf(d.graftPoint()), 1e-3, 5e-5);
  EXPECT_NEAR(d.graftProbability(), d.cdf(d.graftPoint()), 1e-16);
  // Density continuity and normalisation hold to round-off.
  EXPECT_NEAR(d.weibullDensityAtGraft(), d.gaussianDensityAtGraft(), 1e-13);
  EXPECT_NEAR(d.cdf(1e6), 1.0, 1e-15);
  EXPECT_NEAR(d.cdf(std::nextafter(d.graftPoint(), 1.0)), d.cdf(d.graftPoint()), 1e-15);
  double mass, mean, var;
  numericMoments(d, mass, mean, var);
  EXPECT_NEAR(mass, 1.0, 1e-12);
  EXPECT_NEAR(mean, d.mean(), 1e-12);
  EXPECT_NEAR(var, d.variance(), 1e-12);
}

TEST(GraftedGaussWeibull, QuantileRoundTripsOverTheWholeRange) {
  const auto d = evsb();
  const double hHigh = d.quantile(1 - 1e-4);
  for (double h = 1e-3; h <= hHigh; h *= 1.001) EXPECT_NEAR(d.quantile(d.cdf(h)), h, 1e-12 * h) << "h = " << h;
  // Far upper tail through the survival function.
  for (double h = d.gaussianMean(); h <= d.gaussianMean() + 30 * d.gaussianStdDev(); h += 1e-3)
    EXPECT_NEAR(d.quantileFromSurvival(d.survival(h)), h, 1e-12 * h) << "h = " << h;
  // Far lower tail: the Weibull branch keeps relative accuracy down to tiny probabilities.
  EXPECT_NEAR(d.quantile(d.cdf(0.05)), 0.05, 1e-14);
  EXPECT_GT(d.cdf(0.05), 0);
}

TEST(GraftedGaussWeibull, FromGaussianCoreReproducesReferenceTable) {
  // The alternative parametrisation (mu_G, delta_G, m, P_gr; doc/validation.md): mu_G = 1, m = 24, P_gr = 1e-3.
  struct Row { double cov, hGraft, s1, rf, mean, std; };
  const Row rows[] = {{0.10, 0.6919, 0.9227, 1.000032, 1.00001, 0.09998},
                      {0.15, 0.5682, 0.7577, 1.000997, 1.00050, 0.14925},
                      {0.20, 0.4599, 0.6133, 1.002470, 1.00153, 0.19785}};
  for (const auto& r : rows) {
    const auto d = GraftedGaussWeibull::fromGaussianCore(1.0, r.cov, 24, 1e-3);
    EXPECT_NEAR(d.graftPoint(), r.hGraft, 1e-4);
    EXPECT_NEAR(d.weibullScale(), r.s1, 1e-4);
    EXPECT_NEAR(d.normalization(), r.rf, 1e-6);
    EXPECT_NEAR(d.mean(), r.mean, 1e-5);
    EXPECT_NEAR(d.standardDeviation(), r.std, 1e-5);
    EXPECT_NEAR(d.graftProbability(), 1e-3, 1e-12);
    EXPECT_NEAR(d.weibullDensityAtGraft(), d.gaussianDensityAtGraft(), 1e-12);
    EXPECT_NEAR(d.cdf(1e6), 1.0, 1e-15);
    // The two parametrisations describe the same distribution.
    const auto e = GraftedGaussWeibull::fromWeibullTail(24, d.weibullScale(), d.graftPoint(), r.cov);
    EXPECT_NEAR(e.gaussianMean(), 1.0, 1e-10);
  }
}

TEST(GraftedGaussWeibull, RejectsImpossibleParameters) {
  EXPECT_THROW(GraftedGaussWeibull::fromWeibullTail(-1, 0.486, 0.364, 0.25), std::invalid_argument);
  EXPECT_THROW(GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.0), std::invalid_argument);
  // At h_gr = s1 the Weibull density is far above any Gaussian of std 0.25: no continuous graft.
  try {
    GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.486, 0.25);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no Gaussian core"), std::string::npos) << e.what();
  }
}

TEST(GraftedGaussWeibull, SamplingMatchesTheCdf) {
  // Kolmogorov-Smirnov on 20000 inverse-cdf samples; critical value at 0.1 %: 1.949/sqrt(n).
  const auto d = evsb();
  mesofrac::stochastic::RandomEngine engine(3);
  std::vector<double> x(20000);
  for (auto& v : x) v = d.quantile(engine.uniformOpen());
  std::sort(x.begin(), x.end());
  double ks = 0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    ks = std::max({ks, std::fabs(d.cdf(x[i]) - i / n), std::fabs(d.cdf(x[i]) - (i + 1) / n)});
  EXPECT_LT(ks, 1.949 / std::sqrt(n));
}
