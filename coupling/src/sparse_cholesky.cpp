#include "sparse_cholesky.hpp"

#include "fill_reducing_order.hpp"

#include <Tacho.hpp>
#include <Tacho_Driver.hpp>

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

namespace {
using Device = Kokkos::Device<Kokkos::DefaultHostExecutionSpace, Kokkos::HostSpace>;

// Tacho's driver in one precision, with its work arrays kept between solves (allocating and
// zeroing them cost a tenth of a small beam's triangular solves).
template <class Real>
struct Factors {
  using Driver = Tacho::Driver<Real, Device>;
  typename Driver::value_type_array values;
  mutable Driver driver;
  mutable typename Driver::value_type_matrix b, x, work;

  void prepare(int rows, const typename Driver::size_type_array& rowStart, const typename Driver::ordinal_type_array& columns,
               const std::vector<int>& order, bool verbose) {
    values = typename Driver::value_type_array("values", columns.extent(0));
    driver.setMatrixType(2, true);  // symmetric, positive definite: Cholesky
    driver.setVerbose(verbose ? 1 : 0);
    typename Driver::ordinal_type_array permutation("permutation", order.size()), inverse("inverse permutation", order.size());
    for (std::size_t i = 0; i < order.size(); ++i) {
      permutation(i) = order[i];
      inverse(order[i]) = static_cast<int>(i);
    }
    // Tacho's analyze(perm, peri) wants new-to-old first: measured on a Da beam, 6.6 M factor entries
    // and 3.4 GFLOP this way, 41.6 M the other way round (12.5 M in the natural order).
    if (driver.analyze(rows, rowStart, columns, inverse, permutation) != 0)
      throw std::runtime_error("sparse Cholesky: Tacho's analysis failed");
    if (driver.initialize() != 0) throw std::runtime_error("sparse Cholesky: Tacho's initialization failed");
  }
  // False if Tacho found the matrix not positive definite in this precision (its LAPACK potrf throws).
  bool factorize(const std::vector<double>& given) {
    for (std::size_t i = 0; i < given.size(); ++i) values(i) = static_cast<Real>(given[i]);
    try {
      return driver.factorize(values) == 0;
    } catch (const std::exception&) {
      return false;
    }
  }
  void solve(int rows, const double* rhs, double* solution, int count) const {
    const auto n = static_cast<std::size_t>(rows), k = static_cast<std::size_t>(count);
    if (b.extent(1) != k) {
      b = typename Driver::value_type_matrix("b", n, k);
      x = typename Driver::value_type_matrix("x", n, k);
      work = typename Driver::value_type_matrix("t", n, k);
    }
    for (std::size_t c = 0; c < k; ++c)
      for (std::size_t i = 0; i < n; ++i) b(i, c) = static_cast<Real>(rhs[c * n + i]);
    if (driver.solve(x, b, work) != 0) throw std::runtime_error("sparse Cholesky: Tacho's solve failed");
    for (std::size_t c = 0; c < k; ++c)
      for (std::size_t i = 0; i < n; ++i) solution[c * n + i] = static_cast<double>(x(i, c));
  }
  void release() { driver.release(); }
};
}  // namespace

struct SparseCholesky::Impl {
  int rows = 0;
  Precision precision = Precision::Double;
  std::unique_ptr<Factors<double>> inDouble;
  std::unique_ptr<Factors<float>> inSingle;
  bool factorized = false;
  CholeskyFactorCost cost;
  // Rows whose only entry is the diagonal (held and prescribed DOFs, the fixed rotations of FE
  // nodes: a quarter of a Hoover beam's equations) are solved by a division and left out of the
  // factors, which then hold only the coupled rows, renumbered: coupled[k] is the k-th one.
  std::vector<int> coupled, decoupled;
  std::vector<std::size_t> coupledEntries, diagonalEntries;  // positions in the given values
  std::vector<double> diagonal, reducedValues;
  // Single precision: the coupled rows are scaled to a unit diagonal (s_i = 1/sqrt(a_ii)) before
  // they are rounded, so that float keeps the matrix positive definite whatever the units of its
  // rows (translations and rotations, damaged contacts); a matrix that still fails in float is
  // factorized in double, that time only (the choice depends on the values alone: a resumed run
  // makes the same one).
  std::vector<double> rowScale;
  bool inDoubleThisTime = false;
  std::vector<std::size_t> reducedStart;
  std::vector<int> reducedColumns, order;
  std::vector<std::size_t> reducedDiagonal;  // per coupled row: its diagonal's place in reducedValues
  bool verbose = false;
  mutable std::vector<double> reducedRhs, reducedSolution;
  int reducedRows() const { return static_cast<int>(coupled.size()); }

  template <class Real>
  void prepare(std::unique_ptr<Factors<Real>>& f) {
    f = std::make_unique<Factors<Real>>();
    using Driver = Tacho::Driver<double, Device>;
    Driver::size_type_array starts("row start", reducedStart.size());
    Driver::ordinal_type_array cols("columns", reducedColumns.size());
    for (std::size_t i = 0; i < reducedStart.size(); ++i) starts(i) = reducedStart[i];
    for (std::size_t i = 0; i < reducedColumns.size(); ++i) cols(i) = reducedColumns[i];
    f->prepare(reducedRows(), starts, cols, order, verbose);
  }
  void prepareSingle() { prepare(inSingle); }
  void prepareDouble() {
    if (!inDouble) prepare(inDouble);
  }
  // After a failed factorization Tacho's task scheduler may hold what the throw left: start afresh.
  void renewSingle() {
    inSingle->release();
    prepareSingle();
  }
};

SparseCholesky::SparseCholesky(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns, int blockSize,
                               bool verbose, Precision precision)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (rows <= 0 || rowStart.size() != static_cast<std::size_t>(rows) + 1 || rowStart.back() != columns.size())
    throw std::invalid_argument("sparse Cholesky: inconsistent compressed-row pattern");
  s.rows = rows;
  s.precision = precision;
  std::vector<int> reducedIndex(static_cast<std::size_t>(rows), -1);
  for (int r = 0; r < rows; ++r) {
    const auto ur = static_cast<std::size_t>(r);
    const bool alone = rowStart[ur + 1] == rowStart[ur] + 1 && columns[rowStart[ur]] == r;
    if (alone) {
      s.decoupled.push_back(r);
      s.diagonalEntries.push_back(rowStart[ur]);
    } else {
      reducedIndex[ur] = static_cast<int>(s.coupled.size());
      s.coupled.push_back(r);
    }
  }
  // The coupled rows' pattern (a decoupled row's column appears in no other row: the pattern is symmetric).
  std::vector<std::size_t>& reducedStart = s.reducedStart;
  std::vector<int>& reducedColumns = s.reducedColumns;
  reducedStart.assign(1, 0);
  for (int r : s.coupled) {
    const auto ur = static_cast<std::size_t>(r);
    bool hasDiagonal = false;
    for (std::size_t k = rowStart[ur]; k < rowStart[ur + 1]; ++k) {
      const int c = reducedIndex[static_cast<std::size_t>(columns[k])];
      if (c < 0) throw std::invalid_argument("sparse Cholesky: the pattern is not symmetric");
      if (columns[k] == r) {
        s.reducedDiagonal.push_back(reducedColumns.size());
        hasDiagonal = true;
      }
      reducedColumns.push_back(c);
      s.coupledEntries.push_back(k);
    }
    if (!hasDiagonal) throw std::invalid_argument("sparse Cholesky: a row without a diagonal entry");
    reducedStart.push_back(reducedColumns.size());
  }
  if (s.coupled.empty()) return;  // a diagonal matrix
  // Nested dissection of the whole node graph (blocks of blockSize), restricted to the coupled rows
  // in the same order (both orders map a row to its place in the elimination).
  const std::vector<int> fullOrder = nestedDissectionOrder(rows, rowStart, columns, blockSize);
  std::vector<int> eliminated(static_cast<std::size_t>(rows));
  for (int r = 0; r < rows; ++r) eliminated[static_cast<std::size_t>(fullOrder[static_cast<std::size_t>(r)])] = r;
  const int n = s.reducedRows();
  std::vector<int>& order = s.order;
  order.assign(static_cast<std::size_t>(n), 0);
  int place = 0;
  for (int r : eliminated)
    if (reducedIndex[static_cast<std::size_t>(r)] >= 0) order[static_cast<std::size_t>(reducedIndex[static_cast<std::size_t>(r)])] = place++;
  s.cost = choleskyFactorCost(n, reducedStart, reducedColumns, order);
  s.verbose = verbose;
  if (precision == Precision::Single)
    s.prepareSingle();
  else
    s.prepareDouble();
}

SparseCholesky::~SparseCholesky() {
  if (!impl_ || impl_->coupled.empty()) return;
  if (impl_->precision == Precision::Single) impl_->inSingle->release();
  if (impl_->inDouble) impl_->inDouble->release();
}

void SparseCholesky::factorize(const std::vector<double>& values) {
  Impl& s = *impl_;
  if (values.size() != s.coupledEntries.size() + s.diagonalEntries.size())
    throw std::invalid_argument("sparse Cholesky: one value per stored entry");
  s.diagonal.resize(s.decoupled.size());
  for (std::size_t i = 0; i < s.decoupled.size(); ++i) {
    s.diagonal[i] = values[s.diagonalEntries[i]];
    if (!(s.diagonal[i] > 0)) throw std::runtime_error("sparse Cholesky: a non-positive diagonal of a decoupled row");
  }
  if (!s.coupled.empty()) {
    s.reducedValues.resize(s.coupledEntries.size());
    for (std::size_t k = 0; k < s.coupledEntries.size(); ++k) s.reducedValues[k] = values[s.coupledEntries[k]];
    s.inDoubleThisTime = s.precision == Precision::Double;
    if (s.precision == Precision::Single) {
      std::vector<double>& scale = s.rowScale;
      scale.resize(s.coupled.size());
      for (std::size_t r = 0; r < s.coupled.size(); ++r) {
        const double diagonal = s.reducedValues[s.reducedDiagonal[r]];
        if (!(diagonal > 0)) throw std::runtime_error("sparse Cholesky: a non-positive diagonal entry");
        scale[r] = 1.0 / std::sqrt(diagonal);
      }
      std::vector<double> scaled(s.reducedValues.size());
      for (std::size_t r = 0; r < s.coupled.size(); ++r)
        for (std::size_t k = s.reducedStart[r]; k < s.reducedStart[r + 1]; ++k)
          scaled[k] = s.reducedValues[k] * scale[r] * scale[static_cast<std::size_t>(s.reducedColumns[k])];
      if (!s.inSingle->factorize(scaled)) {
        s.renewSingle();
        s.inDoubleThisTime = true;
      }
    }
    if (s.inDoubleThisTime) {
      s.prepareDouble();
      if (!s.inDouble->factorize(s.reducedValues))
        throw std::runtime_error("sparse Cholesky: the matrix is not positive definite (Tacho's factorization failed)");
    }
  }
  s.factorized = true;
}

void SparseCholesky::solve(const double* rhs, double* solution, int count) const {
  const Impl& s = *impl_;
  if (!s.factorized) throw std::logic_error("sparse Cholesky: solve before factorize");
  const auto n = static_cast<std::size_t>(s.rows), m = s.coupled.size();
  for (int c = 0; c < count; ++c) {
    const std::size_t offset = static_cast<std::size_t>(c) * n;
    for (std::size_t i = 0; i < s.decoupled.size(); ++i) {
      const auto r = offset + static_cast<std::size_t>(s.decoupled[i]);
      solution[r] = rhs[r] / s.diagonal[i];
    }
  }
  if (m == 0) return;
  s.reducedRhs.resize(m * static_cast<std::size_t>(count));
  s.reducedSolution.resize(m * static_cast<std::size_t>(count));
  const bool scaled = !s.inDoubleThisTime;  // A = S^-1 (S A S) S^-1: x = S (S A S)^-1 S b
  for (int c = 0; c < count; ++c)
    for (std::size_t k = 0; k < m; ++k)
      s.reducedRhs[static_cast<std::size_t>(c) * m + k] =
          rhs[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(s.coupled[k])] * (scaled ? s.rowScale[k] : 1.0);
  if (s.inDoubleThisTime)
    s.inDouble->solve(s.reducedRows(), s.reducedRhs.data(), s.reducedSolution.data(), count);
  else
    s.inSingle->solve(s.reducedRows(), s.reducedRhs.data(), s.reducedSolution.data(), count);
  for (int c = 0; c < count; ++c)
    for (std::size_t k = 0; k < m; ++k)
      solution[static_cast<std::size_t>(c) * n + static_cast<std::size_t>(s.coupled[k])] =
          s.reducedSolution[static_cast<std::size_t>(c) * m + k] * (scaled ? s.rowScale[k] : 1.0);
}

const CholeskyFactorCost& SparseCholesky::cost() const { return impl_->cost; }

}  // namespace mesofrac::coupling
