#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"
#include "mesofrac/stochastic/nataf.hpp"

using namespace mesofrac::stochastic;

TEST(Nataf, NormalMarginalsNeedNoCorrection) {
  const StandardNormalDistribution n;
  const NatafPair pair(n, n);
  for (double r : {-0.9, -0.3, 0.0, 0.4, 0.95}) EXPECT_NEAR(pair.marginalCorrelation(r), r, 1e-12);
  EXPECT_NEAR(pair.gaussianCorrelation(0.5), 0.5, 1e-10);
}

TEST(Nataf, GraftedMarginalsAgainstReferenceValues) {
  // The reference value by an independent quadrature, +-2e-6.
  const auto cov15 = GraftedGaussWeibull::fromGaussianCore(1.0, 0.15, 24, 1e-3);
  const auto cov20 = GraftedGaussWeibull::fromGaussianCore(1.0, 0.20, 24, 1e-3);
  EXPECT_NEAR(NatafPair(cov15, cov15).marginalCorrelation(0.5), 0.499937, 2e-6);
  EXPECT_NEAR(NatafPair(cov20, cov20).marginalCorrelation(0.5), 0.499801, 2e-6);
  EXPECT_NEAR(NatafPair(cov20, cov20).marginalCorrelation(1.0), 1.0, 1e-12);
}

TEST(Nataf, QuadratureIsConvergedAndInverseIsTight) {
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const NatafPair pair(gw, gw);
  // A rule three times finer, reaching further into the tails, gives the same numbers.
  NatafQuadrature fine;
  fine.cut = 10;
  fine.panelWidth = 0.5;
  fine.pointsPerPanel = 24;
  const NatafPair finePair(gw, gw, fine);
  for (double rz : {0.1, 0.5, 0.9, 0.99}) EXPECT_NEAR(pair.marginalCorrelation(rz), finePair.marginalCorrelation(rz), 1e-12);
  // Symmetry in the marginals' order and self-consistency of the inverse.
  const auto other = GraftedGaussWeibull::fromGaussianCore(1.0, 0.15, 24, 1e-3);
  EXPECT_NEAR(NatafPair(gw, other).marginalCorrelation(0.6), NatafPair(other, gw).marginalCorrelation(0.6), 1e-10);
  for (double target : {0.05, 0.2, 0.5, 0.8, 0.95}) {
    const double rz = pair.gaussianCorrelation(target, 1e-10);
    EXPECT_NEAR(pair.marginalCorrelation(rz), target, 1e-10);
    EXPECT_GE(rz, target - 1e-12);  // the grafted marginal lowers correlation: rho_Z >= rho_X
  }
  EXPECT_THROW(pair.gaussianCorrelation(-0.9999999), std::invalid_argument);
}

TEST(Nataf, TableInterpolatesTheInverse) {
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const NatafPair pair(gw, gw);
  const NatafTable table(gw, 101);
  for (double rx : {0.013, 0.27, 0.5, 0.731, 0.99}) EXPECT_NEAR(table.gaussianCorrelation(rx), pair.gaussianCorrelation(rx), 1e-7);
  EXPECT_GT(table.maximumCorrection(), 0);
  EXPECT_LT(table.maximumCorrection(), 2e-3);  // small for this marginal (value printed by the benchmark)
}

TEST(Nataf, NonPositiveDefiniteMatrixIsRepairedNotAborted) {
  // 79-node 1-D SE grid at h = l/3 (lambda_min ~ 3e-9): the elementwise correction breaks PSD.
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const NatafTable table(gw, 101);
  const int n = 79;
  Eigen::MatrixXd rx(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) rx(i, j) = std::exp(-std::pow((i - j) / 3.0, 2));
  CorrelationRepairReport report;
  const Eigen::MatrixXd rz = correctCorrelationMatrix(rx, table, &report);
  EXPECT_TRUE(report.repaired);
  EXPECT_GT(report.negativeEigenvalues, 0);
  EXPECT_LT(report.smallestEigenvalue, 0);
  EXPECT_FALSE(report.warning.empty());
  EXPECT_LT(report.frobeniusChange, 1e-2);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(rz);
  EXPECT_GE(eig.eigenvalues().minCoeff(), -1e-13);
  for (int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(rz(i, i), 1.0);
  // A matrix that is already fine is left alone.
  CorrelationRepairReport clean;
  const Eigen::MatrixXd same = repairCorrelationMatrix(Eigen::MatrixXd::Identity(4, 4), &clean);
  EXPECT_FALSE(clean.repaired);
  EXPECT_EQ(same, Eigen::MatrixXd::Identity(4, 4));
}

TEST(Nataf, ForwardTableAndSeparableLengthFit) {
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const NatafPair pair(gw, gw);
  const NatafTable table(gw, 101);
  for (double rz : {0.013, 0.27, 0.5, 0.731, 0.99}) EXPECT_NEAR(table.marginalCorrelation(rz), pair.marginalCorrelation(rz), 1e-8);
  const LengthScaleFit fit = fitGaussianLengthScale(table);
  EXPECT_GT(fit.scale, 1.0);
  EXPECT_LT(fit.scale, 1.01);
  EXPECT_NEAR(fit.maxErrorBefore, table.maximumCorrection(), 1e-4);
  EXPECT_LT(fit.maxErrorAfter, 0.6 * fit.maxErrorBefore);
  // For the normal marginal there is nothing to fit.
  const StandardNormalDistribution normal;
  const LengthScaleFit none = fitGaussianLengthScale(NatafTable(normal, 21));
  EXPECT_NEAR(none.scale, 1.0, 1e-6);
  EXPECT_LT(none.maxErrorAfter, 1e-10);
}
