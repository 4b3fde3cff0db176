// Statistical checks of generated fields. Tolerances follow from the sample size R: a sample
// mean of unit-variance values has standard error 1/sqrt(R), a sample variance sqrt(2/R) and a
// sample correlation (1 - rho^2)/sqrt(R). Every check uses 4.5 standard errors (two-sided
// probability of a false alarm about 7e-6 per check; seeds are fixed, so the suite is deterministic).
#include <gtest/gtest.h>

#include <cmath>

#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/field_library.hpp"
#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"
#include "mesofrac/stochastic/nataf.hpp"
#include "mesofrac/stochastic/standard_normal.hpp"

using namespace mesofrac::stochastic;

namespace {
constexpr double kSigmas = 4.5;
constexpr double kLength = 0.04;

SeparableFieldOptions field() {
  SeparableFieldOptions o;
  const double h = kLength / 3;
  o.grid.spacing = {h, h, h};
  o.grid.counts = {31, 13, 4};
  o.correlationLengths = {kLength, kLength, kLength};
  return o;
}

struct Samples {
  std::vector<std::array<double, 3>> points;
  Eigen::MatrixXd gaussian;  // points x R
  Eigen::VectorXd eoleVariance;
};

// The anchor point and its partners at lags 0.25, 0.5, 1 and 1.5 l_c along x, off the grid nodes.
Samples draw(CoefficientSampling sampling, int realizations, bool normalize) {
  FieldLibraryOptions lo;
  lo.realizations = realizations;
  lo.sampling = sampling;
  lo.seed = 17;
  const FieldLibrary library = FieldLibrary::generate(field(), lo);
  Samples s;
  const std::array<double, 3> anchor{0.1503, 0.0807, 0.0201};
  s.points.push_back(anchor);
  for (double lag : {0.25, 0.5, 1.0, 1.5}) s.points.push_back({anchor[0] + lag * kLength, anchor[1], anchor[2]});
  const EoleEvaluator eval(library.decomposition(), normalize);
  s.gaussian = eval.evaluate(s.points, library.coefficients());
  s.eoleVariance = eval.variance(s.points);
  return s;
}

double correlation(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::ArrayXd x = a.array() - a.mean(), y = b.array() - b.mean();
  return (x * y).sum() / std::sqrt((x * x).sum() * (y * y).sum());
}
}  // namespace

TEST(FieldStatistics, GaussianMeanVarianceAndCorrelationAtSeveralLags) {
  const int r = 4000;
  const Samples s = draw(CoefficientSampling::MonteCarlo, r, true);
  const double n = r;
  for (Eigen::Index p = 0; p < s.gaussian.rows(); ++p) {
    const Eigen::VectorXd v = s.gaussian.row(p).transpose();
    EXPECT_NEAR(v.mean(), 0.0, kSigmas / std::sqrt(n)) << "point " << p;
    const double var = (v.array() - v.mean()).square().sum() / (n - 1);
    EXPECT_NEAR(var, 1.0, kSigmas * std::sqrt(2 / n)) << "point " << p;
  }
  const double lags[] = {0.25, 0.5, 1.0, 1.5};
  for (int i = 0; i < 4; ++i) {
    const double target = std::exp(-lags[i] * lags[i]);
    const double rho = correlation(s.gaussian.row(0).transpose(), s.gaussian.row(i + 1).transpose());
    // Statistical error plus the EOLE truncation error (at most 0.02 for 99 % of the trace).
    EXPECT_NEAR(rho, target, kSigmas * (1 - target * target) / std::sqrt(n) + 0.02) << "lag " << lags[i];
  }
}

TEST(FieldStatistics, LhsMeanCoefficientsGiveTheEoleVarianceAndZeroMean) {
  // With LHS-mean every mode's coefficients have exactly zero mean and (1/R) sum xi^2 = 0.98676
  // (R = 24), so the sample mean at any point is zero to round-off and the (1/R) variance is
  // 0.98676 times the EOLE variance up to the cross terms, which annealing keeps small.
  const Samples s = draw(CoefficientSampling::LatinHypercube, 24, false);
  for (Eigen::Index p = 0; p < s.gaussian.rows(); ++p) {
    const Eigen::VectorXd v = s.gaussian.row(p).transpose();
    EXPECT_NEAR(v.mean(), 0.0, 1e-12);
    EXPECT_NEAR(v.squaredNorm() / 24, 0.98676 * s.eoleVariance[p], kSigmas * std::sqrt(2.0 / 24));
  }
}

TEST(FieldStatistics, TransformedFieldHasTheGraftedMarginal) {
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const int r = 4000;
  const Samples s = draw(CoefficientSampling::MonteCarlo, r, true);
  const double n = r;
  Eigen::MatrixXd h(s.gaussian.rows(), s.gaussian.cols());
  for (Eigen::Index i = 0; i < h.size(); ++i) h.data()[i] = gw.fromStandardNormal(s.gaussian.data()[i]);
  for (Eigen::Index p = 0; p < h.rows(); ++p) {
    const Eigen::VectorXd v = h.row(p).transpose();
    EXPECT_NEAR(v.mean(), gw.mean(), kSigmas * gw.standardDeviation() / std::sqrt(n));
    const double var = (v.array() - v.mean()).square().sum() / (n - 1);
    // Var of the sample variance of a non-normal variable: (mu4 - sigma^4)/n; bound mu4 <= 6 sigma^4.
    EXPECT_NEAR(var, gw.variance(), kSigmas * std::sqrt(5.0 / n) * gw.variance());
  }
  // Correlation of H follows the Nataf map of the Gaussian correlation.
  const NatafPair nataf(gw, gw);
  const Eigen::VectorXd anchor = h.row(0).transpose();
  const double lags[] = {0.25, 0.5, 1.0};
  for (int i = 0; i < 3; ++i) {
    const double gaussianRho = correlation(s.gaussian.row(0).transpose(), s.gaussian.row(i + 1).transpose());
    const double expected = nataf.marginalCorrelation(gaussianRho);
    const double rho = correlation(anchor, h.row(i + 1).transpose());
    EXPECT_NEAR(rho, expected, kSigmas * (1 - expected * expected) / std::sqrt(n) + 1e-3) << "lag " << lags[i];
  }
}

TEST(FieldStatistics, FractionBelowTheGraftMatchesItsProbability) {
  // Points 4 l_c apart are practically independent (correlation e^-16); 4000 realizations of
  // 6 x 2 such points give 48,000 nearly independent values, of which P_gr = 1e-3 should lie below
  // h_gr: binomial standard error sqrt(n p (1 - p)).
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  SeparableFieldOptions o;
  const double h = kLength / 3;
  o.grid.spacing = {h, h, h};
  o.grid.counts = {76, 16, 3};
  o.correlationLengths = {kLength, kLength, kLength};
  FieldLibraryOptions lo;
  lo.realizations = 4000;
  lo.sampling = CoefficientSampling::MonteCarlo;
  lo.seed = 23;
  const FieldLibrary library = FieldLibrary::generate(o, lo);
  std::vector<std::array<double, 3>> points;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 2; ++j) points.push_back({0.02 + 4 * kLength * i, 0.03 + 4 * kLength * j, 0.0133});
  const Eigen::MatrixXd g = EoleEvaluator(library.decomposition(), true).evaluate(points, library.coefficients());
  const double zGraft = standard_normal::quantile(gw.graftProbability());
  long below = 0;
  for (Eigen::Index i = 0; i < g.size(); ++i) below += gw.fromStandardNormal(g.data()[i]) < gw.graftPoint();
  const double total = static_cast<double>(g.size()), p = gw.graftProbability();
  EXPECT_NEAR(below, total * p, kSigmas * std::sqrt(total * p * (1 - p)));
  // The transform is exact: below h_gr exactly when the Gaussian value is below Phi^-1(P_gr).
  long belowGaussian = 0;
  for (Eigen::Index i = 0; i < g.size(); ++i) belowGaussian += g.data()[i] < zGraft;
  EXPECT_EQ(below, belowGaussian);
}
