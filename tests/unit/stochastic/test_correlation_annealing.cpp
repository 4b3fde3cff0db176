#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mesofrac/stochastic/correlation_annealing.hpp"
#include "mesofrac/stochastic/latin_hypercube.hpp"

using namespace mesofrac::stochastic;

namespace {
Eigen::MatrixXd lhs(int n, int k, std::uint64_t seed) {
  RandomEngine engine(seed);
  const StandardNormalDistribution normal;
  return latinHypercubeSample({&normal}, n, k, StratumRule::Mean, engine);
}

bool sameColumnValues(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  for (Eigen::Index k = 0; k < a.cols(); ++k) {
    std::vector<double> x(a.col(k).data(), a.col(k).data() + a.rows()), y(b.col(k).data(), b.col(k).data() + b.rows());
    std::sort(x.begin(), x.end());
    std::sort(y.begin(), y.end());
    if (x != y) return false;
  }
  return true;
}
}  // namespace

TEST(CorrelationAnnealing, RemovesSpuriousCorrelationForFewVariables) {
  Eigen::MatrixXd design = lhs(24, 10, 1);
  const Eigen::MatrixXd original = design;
  AnnealingOptions o;
  o.seed = 1;
  const AnnealingReport r = annealCorrelation(design, o);
  EXPECT_TRUE(sameColumnValues(design, original));  // values kept, only reordered
  EXPECT_GT(r.before.rms, 0.05);
  EXPECT_LT(r.after.rms, 3.5e-3);
  EXPECT_LT(r.after.max, 1e-2);
  EXPECT_EQ(r.floor, 0);
  // The report agrees with a fresh computation.
  const CorrelationError e = correlationError(design, Eigen::MatrixXd(), CorrelationMeasure::Pearson);
  EXPECT_DOUBLE_EQ(e.rms, r.after.rms);
}

TEST(CorrelationAnnealing, ReachesTheFloorWhenVariablesOutnumberSamples) {
  Eigen::MatrixXd design = lhs(24, 50, 2);
  AnnealingOptions o;
  o.seed = 2;
  const AnnealingReport r = annealCorrelation(design, o);
  EXPECT_NEAR(r.floor, 0.1548, 1e-4);
  EXPECT_GE(r.after.rms, r.floor * (1 - 1e-9));  // nothing beats the bound: a check of the bound itself
  EXPECT_LE(r.after.rms, 1.01 * r.floor);
}

TEST(CorrelationAnnealing, NonIdentityTargetAndSpearman) {
  Eigen::MatrixXd target = Eigen::MatrixXd::Identity(6, 6);
  target(0, 1) = target(1, 0) = 0.7;
  target(2, 4) = target(4, 2) = -0.3;
  for (auto measure : {CorrelationMeasure::Pearson, CorrelationMeasure::Spearman}) {
    Eigen::MatrixXd design = lhs(24, 6, 3);
    AnnealingOptions o;
    o.target = target;
    o.measure = measure;
    const AnnealingReport r = annealCorrelation(design, o);
    EXPECT_LT(r.after.rms, 3.5e-3);
    EXPECT_LT(r.after.max, 1e-2);
    const Eigen::MatrixXd c = sampleCorrelation(design, measure);
    EXPECT_NEAR(c(0, 1), 0.7, 1e-2);
    EXPECT_NEAR(c(2, 4), -0.3, 1e-2);
  }
}

TEST(CorrelationAnnealing, IncrementalBookkeepingAndReproducibility) {
  Eigen::MatrixXd a = lhs(24, 20, 4), b = a;
  AnnealingOptions o;
  o.seed = 9;
  o.stages = 400;
  o.coolingFactor = 0.99;  // long and hot, so that well over 10^6 swaps are accepted
  o.trialsPerStagePerEntry = 40;
  const AnnealingReport ra = annealCorrelation(a, o);
  const AnnealingReport rb = annealCorrelation(b, o);
  EXPECT_GT(ra.accepted, 1000000);
  EXPECT_LT(ra.maxIncrementalDrift, 1e-12);
  EXPECT_EQ(a, b);  // bit for bit
  EXPECT_EQ(ra.after.rms, rb.after.rms);
}

TEST(CorrelationAnnealing, TwentyVariables) {
  Eigen::MatrixXd design = lhs(24, 20, 4);
  const AnnealingReport r = annealCorrelation(design, AnnealingOptions());
  EXPECT_LT(r.after.rms, 8e-3);
  EXPECT_LT(r.after.max, 2.5e-2);
}

TEST(CorrelationAnnealing, HigherExponentLowersTheLargestEntry) {
  Eigen::MatrixXd rms = lhs(24, 40, 5), maxish = rms;
  AnnealingOptions o;
  const AnnealingReport r2 = annealCorrelation(rms, o);
  o.objectiveExponent = 8;
  const AnnealingReport r8 = annealCorrelation(maxish, o);
  EXPECT_LT(r8.after.max, r2.after.max);
}

TEST(CorrelationAnnealing, RejectsBadInput) {
  Eigen::MatrixXd design = lhs(10, 3, 6);
  AnnealingOptions o;
  o.target = Eigen::MatrixXd::Identity(3, 3);
  o.target(0, 1) = 0.5;  // not symmetric
  EXPECT_THROW(annealCorrelation(design, o), std::invalid_argument);
  o.target = Eigen::MatrixXd();
  o.objectiveExponent = 3;
  EXPECT_THROW(annealCorrelation(design, o), std::invalid_argument);
  Eigen::MatrixXd constant = Eigen::MatrixXd::Ones(10, 3);
  EXPECT_THROW(annealCorrelation(constant, AnnealingOptions()), std::invalid_argument);
}
