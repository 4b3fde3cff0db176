#include <gtest/gtest.h>

#include <cmath>

#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/random_engine.hpp"

using namespace mesofrac::stochastic;

namespace {
SeparableFieldOptions field() {
  SeparableFieldOptions o;
  const double l = 0.04, h = l / 3;
  o.grid.origin = {-0.1, 0.0, 0.0};
  o.grid.spacing = {h, h, h};
  o.grid.counts = {16, 11, 5};
  o.correlationLengths = {l, l, l};
  o.traceFraction = 0.99;
  return o;
}

std::vector<std::array<double, 3>> randomPoints(const RegularGrid& g, int count, std::uint64_t seed) {
  RandomEngine e(seed);
  std::vector<std::array<double, 3>> p(static_cast<std::size_t>(count));
  for (auto& x : p)
    for (std::size_t d = 0; d < 3; ++d) x[d] = g.origin[d] + e.uniformOpen() * g.spacing[d] * (g.counts[d] - 1);
  return p;
}

// Textbook EOLE: H(x) = sum_k xi_k / sqrt(lambda_k) phi_k^T C(x, chi), with the full-grid vectors.
double directEole(const SeparableEoleDecomposition& dec, const Eigen::VectorXd& xi, const std::array<double, 3>& x) {
  const auto& g = dec.options().grid;
  const auto& l = dec.options().correlationLengths;
  Eigen::VectorXd c(static_cast<Eigen::Index>(g.nodeCount()));
  for (std::size_t n = 0; n < g.nodeCount(); ++n) {
    const auto y = g.node(n);
    double s = 0;
    for (std::size_t d = 0; d < 3; ++d) s += std::pow((x[d] - y[d]) / l[d], 2);
    c[static_cast<Eigen::Index>(n)] = std::exp(-s);
  }
  double value = 0;
  for (std::size_t k = 0; k < dec.modeCount(); ++k) {
    const auto& m = dec.modes()[k];
    double projection = 0;
    for (std::size_t n = 0; n < g.nodeCount(); ++n) {
      const int i = static_cast<int>(n % g.counts[0]), j = static_cast<int>((n / g.counts[0]) % g.counts[1]),
                kk = static_cast<int>(n / (g.counts[0] * g.counts[1]));
      projection += dec.axis(0).eigenvectors(i, m.axisIndex[0]) * dec.axis(1).eigenvectors(j, m.axisIndex[1]) *
                    dec.axis(2).eigenvectors(kk, m.axisIndex[2]) * c[static_cast<Eigen::Index>(n)];
    }
    value += xi[static_cast<Eigen::Index>(k)] / std::sqrt(m.eigenvalue) * projection;
  }
  return value;
}
}  // namespace

TEST(EoleEvaluator, AgreesWithTheDirectFormula) {
  const SeparableEoleDecomposition dec(field());
  const EoleEvaluator eval(dec, false);
  RandomEngine e(1);
  Eigen::MatrixXd xi(static_cast<Eigen::Index>(dec.modeCount()), 2);
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi.data()[i] = e.standardNormal();
  const auto points = randomPoints(dec.options().grid, 20, 2);
  const Eigen::MatrixXd values = eval.evaluate(points, xi);
  for (std::size_t p = 0; p < points.size(); ++p)
    for (Eigen::Index r = 0; r < 2; ++r)
      EXPECT_NEAR(values(static_cast<Eigen::Index>(p), r), directEole(dec, xi.col(r), points[p]), 1e-10);
}

TEST(EoleEvaluator, NodeVarianceAveragesToTheRetainedTrace) {
  // At grid nodes the EOLE variance is the discrete KL variance: its node mean is exactly the
  // retained trace fraction.
  const SeparableEoleDecomposition dec(field());
  const EoleEvaluator eval(dec, false);
  std::vector<std::array<double, 3>> nodes;
  for (std::size_t n = 0; n < dec.options().grid.nodeCount(); ++n) nodes.push_back(dec.options().grid.node(n));
  const Eigen::VectorXd v = eval.variance(nodes);
  EXPECT_NEAR(v.mean(), dec.retainedTraceFraction(), 1e-12);
  EXPECT_LE(v.maxCoeff(), 1 + 1e-12);
  EXPECT_GT(v.minCoeff(), 0.9);
}

TEST(EoleEvaluator, NormalizedVarianceIsOne) {
  const SeparableEoleDecomposition dec(field());
  const EoleEvaluator eval(dec, true);
  const auto points = randomPoints(dec.options().grid, 50, 3);
  // Variance of the normalised field = sum_k (f_k / sqrt(v))^2 = 1: check with identity coefficients.
  const Eigen::MatrixXd values =
      eval.evaluate(points, Eigen::MatrixXd::Identity(static_cast<Eigen::Index>(dec.modeCount()),
                                                      static_cast<Eigen::Index>(dec.modeCount())));
  for (Eigen::Index p = 0; p < values.rows(); ++p) EXPECT_NEAR(values.row(p).squaredNorm(), 1.0, 1e-12);
}

TEST(EoleEvaluator, ResultDoesNotDependOnWhichPointsAreEvaluatedTogether) {
  const SeparableEoleDecomposition dec(field());
  const EoleEvaluator eval(dec, false);
  RandomEngine e(4);
  Eigen::MatrixXd xi(static_cast<Eigen::Index>(dec.modeCount()), 3);
  for (Eigen::Index i = 0; i < xi.size(); ++i) xi.data()[i] = e.standardNormal();
  const auto all = randomPoints(dec.options().grid, 300, 5);
  const Eigen::MatrixXd full = eval.evaluate(all, xi);
  // A split at a block boundary, as the MPI ranks use it, is bit-identical.
  const std::size_t split = 2 * EoleEvaluator::kBlockSize;
  const std::vector<std::array<double, 3>> first(all.begin(), all.begin() + split), second(all.begin() + split, all.end());
  const Eigen::MatrixXd a = eval.evaluate(first, xi), b = eval.evaluate(second, xi);
  EXPECT_EQ(a, full.topRows(static_cast<Eigen::Index>(split)));
  EXPECT_EQ(b, full.bottomRows(static_cast<Eigen::Index>(all.size() - split)));
}

TEST(EoleEvaluator, RejectsCoefficientsOfTheWrongSize) {
  const SeparableEoleDecomposition dec(field());
  const EoleEvaluator eval(dec, false);
  EXPECT_THROW(eval.evaluate(randomPoints(dec.options().grid, 3, 1), Eigen::MatrixXd::Zero(3, 1)), std::invalid_argument);
}

TEST(EoleEvaluator, Evsb2015GridNodeVariance) {
  // 79 x 59 x 14 at h = l_c/3, 99 %: node-mean variance = retained fraction (0.9900); the deficit
  // is largest at the 8 corners (0.95123, confirmed by an independent numpy computation) and
  // smallest inside (0.99179 at the centre node).
  SeparableFieldOptions o;
  const double l = 0.04, h = l / 3;
  o.grid.spacing = {h, h, h};
  o.grid.counts = {79, 59, 14};
  o.correlationLengths = {l, l, l};
  const SeparableEoleDecomposition dec(o);
  const EoleEvaluator eval(dec, false);
  std::vector<std::array<double, 3>> nodes;
  for (std::size_t n = 0; n < o.grid.nodeCount(); ++n) nodes.push_back(o.grid.node(n));
  const Eigen::VectorXd v = eval.variance(nodes);
  EXPECT_NEAR(v.mean(), 0.9900, 1e-4);
  EXPECT_NEAR(v.mean(), dec.retainedTraceFraction(), 1e-12);
  EXPECT_NEAR(v.minCoeff(), 0.95123, 1e-5);
  EXPECT_NEAR(v[0], 0.95123, 1e-5);
  EXPECT_NEAR(v[39 + 79 * (29 + 59 * 7)], 0.99179, 1e-5);
}
