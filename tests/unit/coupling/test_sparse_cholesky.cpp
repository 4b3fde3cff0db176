// The sparse Cholesky factors against a dense Cholesky of the same matrix: random symmetric
// positive-definite matrices in node blocks of 6, some of whose rows are decoupled (only a
// diagonal entry, as the held DOFs and the fixed rotations of FE nodes are) and left out of the
// factors. Double factors solve to round-off; single factors to single precision, which is
// what a preconditioner needs.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Kokkos_Core.hpp>

#include <random>
#include <set>
#include <vector>

#include "sparse_cholesky.hpp"

using mesofrac::coupling::SparseCholesky;

namespace {

// Tacho needs Kokkos; the test program initializes it once.
struct KokkosSession {
  KokkosSession() { Kokkos::initialize(); }
  ~KokkosSession() { Kokkos::finalize(); }
};
const KokkosSession kokkos;

struct Csr {
  int n = 0;
  std::vector<std::size_t> rowStart{0};
  std::vector<int> columns;
  std::vector<double> values;
  Eigen::MatrixXd dense;
};

// `nodes` blocks of 6; every `decoupledEvery`-th row only on its diagonal (0: none).
Csr randomMatrix(int nodes, int decoupledEvery, unsigned seed) {
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> value(-1, 1);
  const int n = 6 * nodes;
  std::vector<char> decoupled(static_cast<std::size_t>(n), 0);
  for (int r = 0; decoupledEvery > 0 && r < n; ++r) decoupled[static_cast<std::size_t>(r)] = r % decoupledEvery == 2;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  // Each node coupled to a few random others (whole 6 x 6 blocks).
  std::uniform_int_distribution<int> other(0, nodes - 1);
  for (int i = 0; i < nodes; ++i)
    for (int k = 0; k < 3; ++k) {
      const int j = other(random);
      for (int p = 0; p < 6; ++p)
        for (int q = 0; q < 6; ++q) {
          const double v = value(random);
          a(6 * i + p, 6 * j + q) += v;
          a(6 * j + q, 6 * i + p) += v;
        }
    }
  for (int r = 0; r < n; ++r)
    if (decoupled[static_cast<std::size_t>(r)]) {
      a.row(r).setZero();
      a.col(r).setZero();
    }
  Eigen::MatrixXd spd = a * a.transpose();  // keeps decoupled rows decoupled
  for (int r = 0; r < n; ++r) spd(r, r) += decoupled[static_cast<std::size_t>(r)] ? 0.5 + r % 3 : 1.0;
  Csr m;
  m.n = n;
  m.dense = spd;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c)
      if (spd(r, c) != 0 || r == c) {
        m.columns.push_back(c);
        m.values.push_back(spd(r, c));
      }
    m.rowStart.push_back(m.columns.size());
  }
  return m;
}

double relativeError(const Csr& m, SparseCholesky::Precision precision) {
  SparseCholesky factors(m.n, m.rowStart, m.columns, 6, false, precision);
  factors.factorize(m.values);
  std::mt19937 random(7);
  std::uniform_real_distribution<double> value(-1, 1);
  Eigen::MatrixXd b(m.n, 2);
  for (int i = 0; i < b.size(); ++i) b.data()[i] = value(random);
  Eigen::MatrixXd x(m.n, 2);
  factors.solve(b.data(), x.data(), 2);
  const Eigen::MatrixXd exact = m.dense.llt().solve(b);
  return (x - exact).norm() / exact.norm();
}

}  // namespace

TEST(SparseCholesky, DoubleFactorsSolveToRoundOff) {
  EXPECT_LT(relativeError(randomMatrix(40, 0, 1), SparseCholesky::Precision::Double), 1e-11);
}

TEST(SparseCholesky, DecoupledRowsAreSolvedByDivisionAndLeftOutOfTheFactors) {
  const Csr coupled = randomMatrix(40, 0, 3), withDecoupled = randomMatrix(40, 4, 3);
  EXPECT_LT(relativeError(withDecoupled, SparseCholesky::Precision::Double), 1e-11);
  const SparseCholesky full(coupled.n, coupled.rowStart, coupled.columns, 6);
  const SparseCholesky reduced(withDecoupled.n, withDecoupled.rowStart, withDecoupled.columns, 6);
  // A quarter of the rows is decoupled: the factor holds fewer entries, none for those rows.
  EXPECT_LT(reduced.cost().entries, full.cost().entries);
  EXPECT_LT(reduced.cost().entries, full.cost().entries - withDecoupled.n / 4);
}

TEST(SparseCholesky, SingleFactorsSolveToSinglePrecision) {
  for (int decoupledEvery : {0, 4}) {
    const double error = relativeError(randomMatrix(40, decoupledEvery, 5), SparseCholesky::Precision::Single);
    EXPECT_LT(error, 1e-3) << decoupledEvery;
    EXPECT_GT(error, 1e-12) << "single factors solve in single precision, not in double";
  }
}

TEST(SparseCholesky, ADiagonalMatrixNeedsNoFactors) {
  Csr m;
  m.n = 12;
  for (int r = 0; r < m.n; ++r) {
    m.columns.push_back(r);
    m.values.push_back(1.0 + r);
    m.rowStart.push_back(m.columns.size());
  }
  SparseCholesky factors(m.n, m.rowStart, m.columns, 6);
  factors.factorize(m.values);
  std::vector<double> b(12, 2.0), x(12);
  factors.solve(b.data(), x.data(), 1);
  for (int r = 0; r < m.n; ++r) EXPECT_DOUBLE_EQ(x[static_cast<std::size_t>(r)], 2.0 / (1.0 + r));
  EXPECT_EQ(factors.cost().entries, 0);
}

// A matrix positive definite in double but singular once rounded to float (even scaled to a unit
// diagonal, its off-diagonal 1 - 1e-9 becomes 1): single factors fall back to double for it, and
// the solution along the nearly null direction is still right.
TEST(SparseCholesky, SingleFactorsFallBackToDoubleWhereFloatLosesDefiniteness) {
  Csr m;
  m.n = 6;
  m.dense = Eigen::MatrixXd::Identity(6, 6);
  m.dense(0, 1) = m.dense(1, 0) = 1 - 1e-9;
  for (int r = 0; r < m.n; ++r) {
    for (int c = 0; c < m.n; ++c)
      if (m.dense(r, c) != 0) {
        m.columns.push_back(c);
        m.values.push_back(m.dense(r, c));
      }
    m.rowStart.push_back(m.columns.size());
  }
  SparseCholesky factors(m.n, m.rowStart, m.columns, 6, false, SparseCholesky::Precision::Single);
  factors.factorize(m.values);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(6), x(6);
  b[0] = 1;
  b[1] = -1;
  factors.solve(b.data(), x.data(), 1);
  const Eigen::VectorXd exact = m.dense.llt().solve(b);
  EXPECT_LT((x - exact).norm() / exact.norm(), 1e-5);
}
