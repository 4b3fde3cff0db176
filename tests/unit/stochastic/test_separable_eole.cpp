#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "mesofrac/stochastic/separable_eole.hpp"

using namespace mesofrac::stochastic;

namespace {
SeparableFieldOptions smallField(double fraction) {
  SeparableFieldOptions o;
  o.grid.origin = {0.1, -0.2, 0.05};
  o.grid.spacing = {0.01, 0.012, 0.015};
  o.grid.counts = {7, 5, 3};
  o.correlationLengths = {0.03, 0.036, 0.04};
  o.traceFraction = fraction;
  return o;
}

Eigen::MatrixXd denseCorrelation(const SeparableFieldOptions& o) {
  const auto n = static_cast<Eigen::Index>(o.grid.nodeCount());
  Eigen::MatrixXd c(n, n);
  for (Eigen::Index a = 0; a < n; ++a)
    for (Eigen::Index b = 0; b < n; ++b) {
      const auto x = o.grid.node(static_cast<std::size_t>(a)), y = o.grid.node(static_cast<std::size_t>(b));
      double s = 0;
      for (std::size_t d = 0; d < 3; ++d) s += std::pow((x[d] - y[d]) / o.correlationLengths[d], 2);
      c(a, b) = std::exp(-s);
    }
  return c;
}

// The full-grid eigenvector of a mode: the Kronecker product of its 1-D vectors (x fastest).
Eigen::VectorXd modeVector(const SeparableEoleDecomposition& dec, const FieldMode& m) {
  const auto& g = dec.options().grid;
  Eigen::VectorXd v(static_cast<Eigen::Index>(g.nodeCount()));
  for (int k = 0; k < g.counts[2]; ++k)
    for (int j = 0; j < g.counts[1]; ++j)
      for (int i = 0; i < g.counts[0]; ++i)
        v[i + g.counts[0] * (j + g.counts[1] * k)] = dec.axis(0).eigenvectors(i, m.axisIndex[0]) *
                                                     dec.axis(1).eigenvectors(j, m.axisIndex[1]) *
                                                     dec.axis(2).eigenvectors(k, m.axisIndex[2]);
  return v;
}
}  // namespace

TEST(SeparableEole, KroneckerEigenpairsEqualDenseEigenpairs) {
  const auto o = smallField(1.0);
  const SeparableEoleDecomposition dec(o);
  const Eigen::MatrixXd c = denseCorrelation(o);
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(c);
  std::vector<double> denseValues(dense.eigenvalues().data(), dense.eigenvalues().data() + c.rows());
  std::sort(denseValues.rbegin(), denseValues.rend());
  // Every retained product eigenvalue matches the dense spectrum in order, and its Kronecker
  // vector is an eigenvector of the dense matrix.
  ASSERT_GT(dec.modeCount(), 0u);
  for (std::size_t k = 0; k < dec.modeCount(); ++k) {
    EXPECT_NEAR(dec.modes()[k].eigenvalue, denseValues[k], 1e-10) << "mode " << k;
    const Eigen::VectorXd v = modeVector(dec, dec.modes()[k]);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    EXPECT_LT((c * v - dec.modes()[k].eigenvalue * v).norm(), 1e-10) << "mode " << k;
  }
  // Sorted, and the trace is the node count.
  for (std::size_t k = 1; k < dec.modeCount(); ++k) EXPECT_GE(dec.modes()[k - 1].eigenvalue, dec.modes()[k].eigenvalue);
  EXPECT_NEAR(c.trace(), static_cast<double>(o.grid.nodeCount()), 1e-12);
}

TEST(SeparableEole, TruncationKeepsTheFewestModesReachingTheFraction) {
  const SeparableEoleDecomposition dec(smallField(0.9));
  double sum = 0;
  for (const auto& m : dec.modes()) sum += m.eigenvalue;
  const double trace = 105;
  EXPECT_GE(sum, 0.9 * trace);
  EXPECT_LT(sum - dec.modes().back().eigenvalue, 0.9 * trace);
  EXPECT_NEAR(dec.retainedTraceFraction(), sum / trace, 1e-15);
}

TEST(SeparableEole, Evsb2015GridRegression) {
  // 79 x 59 x 14 nodes at h = l_c/3, l_c = 40 mm, 99 % of the trace (the EVSB 2015 field grid).
  SeparableFieldOptions o;
  const double lc = 0.040, h = lc / 3;
  o.grid.spacing = {h, h, h};
  o.grid.counts = {79, 59, 14};
  o.correlationLengths = {lc, lc, lc};
  o.traceFraction = 0.99;
  const SeparableEoleDecomposition dec(o);
  EXPECT_EQ(dec.modeCount(), 5292u);
  EXPECT_EQ(dec.usedAxisModes(), (std::array<int, 3>{41, 31, 8}));
  EXPECT_GE(dec.retainedTraceFraction(), 0.99);
  EXPECT_LT(dec.memoryBytes(), 1u << 20);  // factors and modes: well under 1 MB
}

TEST(SeparableEole, DegenerateAxisGivesAPlanarField) {
  auto o = smallField(1.0);
  o.grid.counts[2] = 1;
  const SeparableEoleDecomposition dec(o);
  EXPECT_TRUE(dec.axis(2).degenerate);
  EXPECT_EQ(dec.usedAxisModes()[2], 1);
}

TEST(SeparableEole, RejectsBadOptions) {
  auto bad = smallField(0.99);
  bad.correlationLengths[1] = -0.04;
  EXPECT_THROW(SeparableEoleDecomposition{bad}, std::invalid_argument);
  bad = smallField(1.5);
  EXPECT_THROW(SeparableEoleDecomposition{bad}, std::invalid_argument);
  bad = smallField(0.0);
  EXPECT_THROW(SeparableEoleDecomposition{bad}, std::invalid_argument);
  bad = smallField(0.99);
  bad.grid.spacing[0] = 0;
  EXPECT_THROW(SeparableEoleDecomposition{bad}, std::invalid_argument);
}

// The stored eigenvectors must not depend on round-off: a correlation length changed in its last
// digits (what another CPU or vectorisation does to the matrix) gives the same factors, signs
// included. On a uniform grid half the eigenvectors are antisymmetric, so "the largest component is
// positive" was no rule: which of the two equal largest components won depended on the machine.
TEST(SeparableEole, EigenvectorSignsDoNotDependOnRoundOff) {
  SeparableFieldOptions a = smallField(0.999);
  a.grid.counts = {16, 13, 5};
  a.grid.spacing = {0.016, 0.01, 0.01};
  a.correlationLengths = {0.05, 0.04, 0.03};
  int flips = 0;
  for (double relative : {1e-15, -3e-15, 1e-14, -1e-13}) {
    SeparableFieldOptions b = a;
    for (double& l : b.correlationLengths) l *= 1 + relative;
    const SeparableEoleDecomposition da(a), db(b);
    for (int d = 0; d < 3; ++d) {
      const Eigen::MatrixXd& va = da.axis(d).eigenvectors;
      const Eigen::MatrixXd& vb = db.axis(d).eigenvectors;
      ASSERT_EQ(va.cols(), vb.cols());
      for (Eigen::Index c = 0; c < va.cols(); ++c) {
        EXPECT_LT((va.col(c) - vb.col(c)).norm(), 1e-8) << "axis " << d << " mode " << c << ", relative change " << relative;
        if ((va.col(c) + vb.col(c)).norm() < 1e-8) ++flips;
      }
    }
  }
  EXPECT_EQ(flips, 0);
}
