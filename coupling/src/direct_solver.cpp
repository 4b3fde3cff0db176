// Includes Amesos2 (and through it KLU2's macros): must never include CGAL.
#include "direct_solver.hpp"

#include "root_errors.hpp"
#include "sparse_cholesky.hpp"

#include <Amesos2.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

namespace {
using Map = Tpetra::Map<>;
using Matrix = Tpetra::CrsMatrix<double>;
using MultiVector = Tpetra::MultiVector<double>;
using LO = Map::local_ordinal_type;
using GO = Map::global_ordinal_type;

std::vector<int> offsetsOf(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  for (std::size_t r = 1; r < counts.size(); ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  return offsets;
}
}  // namespace

GatheredPattern::GatheredPattern(const Matrix& matrix, MPI_Comm comm) : comm_(comm) {
  const auto rowMap = matrix.getRowMap();
  const std::size_t rows = rowMap->getNodeNumElements();
  Teuchos::Array<GO> cols(matrix.getNodeMaxNumRowEntries());
  Teuchos::Array<double> vals(cols.size());
  std::vector<int> myColumns, myLengths, order;
  // Each owned entry in column order, and its place in the local CSR values (a row copy returns a
  // row's entries in storage order): values() then reads them straight from the array.
  const auto graph = matrix.getCrsGraph()->getLocalGraphHost();
  for (std::size_t i = 0; i < rows; ++i) {
    std::size_t count = 0;
    matrix.getGlobalRowCopy(rowMap->getGlobalElement(static_cast<LO>(i)), cols(), vals(), count);
    order.resize(count);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return cols[a] < cols[b]; });
    for (int j : order) {
      myColumns.push_back(static_cast<int>(cols[j]));
      positions_.push_back(static_cast<std::size_t>(graph.row_map(i)) + static_cast<std::size_t>(j));
    }
    myLengths.push_back(static_cast<int>(count));
  }
  ownedEntries_ = static_cast<int>(myColumns.size());
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const int myRows = static_cast<int>(rows);
  entryCounts_.assign(static_cast<std::size_t>(size), 0);
  std::vector<int> rowCounts(static_cast<std::size_t>(size), 0);
  MPI_Gather(&ownedEntries_, 1, MPI_INT, entryCounts_.data(), 1, MPI_INT, 0, comm);
  MPI_Gather(&myRows, 1, MPI_INT, rowCounts.data(), 1, MPI_INT, 0, comm);
  entryOffsets_ = offsetsOf(entryCounts_);
  const std::vector<int> rowOffsets = offsetsOf(rowCounts);
  const std::size_t totalEntries = rank == 0 ? static_cast<std::size_t>(entryOffsets_.back() + entryCounts_.back()) : 0;
  const std::size_t totalRows = rank == 0 ? static_cast<std::size_t>(rowOffsets.back() + rowCounts.back()) : 0;
  columns_.resize(totalEntries);
  std::vector<int> lengths(totalRows);
  MPI_Gatherv(myColumns.data(), ownedEntries_, MPI_INT, columns_.data(), entryCounts_.data(), entryOffsets_.data(), MPI_INT, 0, comm);
  MPI_Gatherv(myLengths.data(), myRows, MPI_INT, lengths.data(), rowCounts.data(), rowOffsets.data(), MPI_INT, 0, comm);
  for (int length : lengths) rowStart_.push_back(rowStart_.back() + static_cast<std::size_t>(length));
}

std::vector<double> GatheredPattern::values(const Matrix& matrix) const {
  const auto values = matrix.getLocalMatrixHost().values;
  if (!matrix.isFillComplete() || positions_.size() != static_cast<std::size_t>(ownedEntries_) ||
      (!positions_.empty() && positions_.back() >= static_cast<std::size_t>(values.extent(0))))
    throw std::logic_error("gathered pattern: the matrix's graph changed");
  std::vector<double> mine(positions_.size());
  for (std::size_t k = 0; k < positions_.size(); ++k) mine[k] = values(positions_[k]);
  std::vector<double> all(columns_.size());
  MPI_Gatherv(mine.data(), ownedEntries_, MPI_DOUBLE, all.data(), entryCounts_.data(), entryOffsets_.data(), MPI_DOUBLE, 0, comm_);
  return all;
}

// KLU2 through Amesos2 on a serial Tpetra copy (refactor = a fresh copy and factorization).
struct DirectSolver::Klu2 {
  Teuchos::RCP<Matrix> serial;
  Teuchos::RCP<Amesos2::Solver<Matrix, MultiVector>> solver;

  Klu2(const GatheredPattern& pattern, const std::vector<double>& values, std::size_t n) {
    const auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    const auto serialMap = Teuchos::rcp(new Map(n, 0, self));
    const auto& start = pattern.rowStart();
    Teuchos::Array<std::size_t> lengths(n);
    for (std::size_t r = 0; r < n; ++r) lengths[r] = start[r + 1] - start[r];
    serial = Teuchos::rcp(new Matrix(serialMap, lengths()));
    for (std::size_t r = 0; r < n; ++r) {
      const Teuchos::Array<GO> cols(pattern.columns().begin() + static_cast<std::ptrdiff_t>(start[r]),
                                    pattern.columns().begin() + static_cast<std::ptrdiff_t>(start[r + 1]));
      serial->insertGlobalValues(static_cast<GO>(r), cols(), Teuchos::ArrayView<const double>(&values[start[r]], lengths[r]));
    }
    serial->fillComplete();
    solver = Amesos2::create<Matrix, MultiVector>("KLU2", serial);
    solver->symbolicFactorization();
    solver->numericFactorization();
  }

  void solve(const std::vector<double>& b, std::vector<double>& x, std::size_t n, std::size_t k) const {
    auto bs = Teuchos::rcp(new MultiVector(serial->getRowMap(), k)), y = Teuchos::rcp(new MultiVector(serial->getRowMap(), k));
    for (std::size_t c = 0; c < k; ++c) {
      auto out = bs->getDataNonConst(c);
      std::copy(b.begin() + static_cast<std::ptrdiff_t>(c * n), b.begin() + static_cast<std::ptrdiff_t>((c + 1) * n), out.begin());
    }
    solver->solve(y.ptr(), bs.ptr());
    for (std::size_t c = 0; c < k; ++c) {
      const auto result = y->getData(c);
      std::copy(result.begin(), result.end(), x.begin() + static_cast<std::ptrdiff_t>(c * n));
    }
  }
};

DirectSolver::DirectSolver(const Matrix& matrix, MPI_Comm comm, bool cholesky, std::shared_ptr<const GatheredPattern> pattern,
                           bool verbose, bool keepValues, bool singleFactors)
    : comm_(comm),
      n_(matrix.getRowMap()->getGlobalNumElements()),
      pattern_(pattern ? std::move(pattern) : std::make_shared<const GatheredPattern>(matrix, comm)),
      keepValues_(keepValues),
      singleFactors_(singleFactors) {
  factorizeOnRoot(pattern_->values(matrix), cholesky, verbose);
}

DirectSolver::DirectSolver(const Matrix& matrix, MPI_Comm comm, std::shared_ptr<const GatheredPattern> pattern,
                           const std::vector<double>& values, bool verbose, bool singleFactors)
    : comm_(comm),
      n_(matrix.getRowMap()->getGlobalNumElements()),
      pattern_(std::move(pattern)),
      keepValues_(true),
      singleFactors_(singleFactors) {
  factorizeOnRoot(values, true, verbose);
}

void DirectSolver::factorizeOnRoot(const std::vector<double>& values, bool cholesky, bool verbose) {
  onRootForAll(comm_, [&] {
    matrixEntries_ = static_cast<long long>(values.size());
    if (cholesky) {
      cholesky_ = std::make_unique<SparseCholesky>(static_cast<int>(n_), pattern_->rowStart(), pattern_->columns(), 6, verbose,
                                                   singleFactors_ ? SparseCholesky::Precision::Single : SparseCholesky::Precision::Double);
      cholesky_->factorize(values);
      factorCost_ = cholesky_->cost();
      if (keepValues_) factoredValues_ = values;
    } else {
      klu2_ = std::make_unique<Klu2>(*pattern_, values, n_);
    }
  });
  MPI_Bcast(&matrixEntries_, 1, MPI_LONG_LONG, 0, comm_);
  MPI_Bcast(&factorCost_.entries, 1, MPI_LONG_LONG, 0, comm_);
  MPI_Bcast(&factorCost_.flops, 1, MPI_DOUBLE, 0, comm_);
}

DirectSolver::~DirectSolver() = default;

void DirectSolver::refactor(const Matrix& matrix) {
  std::vector<double> values = pattern_->values(matrix);  // collective
  onRootForAll(comm_, [&] {
    if (cholesky_) cholesky_->factorize(values);
    if (klu2_) klu2_ = std::make_unique<Klu2>(*pattern_, values, n_);
    if (cholesky_ && keepValues_) factoredValues_ = std::move(values);
  });
}

void DirectSolver::solve(const MultiVector& rhs, std::vector<double>& solution) const {
  const std::size_t k = rhs.getNumVectors();
  int rank = 0, size = 1;
  MPI_Comm_rank(comm_, &rank);
  MPI_Comm_size(comm_, &size);
  const auto rowMap = rhs.getMap();
  const int mine = static_cast<int>(rowMap->getNodeNumElements());
  std::vector<int> counts(static_cast<std::size_t>(size));
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, comm_);
  const std::vector<int> offsets = offsetsOf(counts);
  std::vector<double> b(rank == 0 ? n_ * k : 0);
  solution.assign(n_ * k, 0.0);
  for (std::size_t c = 0; c < k; ++c) {
    const auto column = rhs.getData(c);
    MPI_Gatherv(column.getRawPtr(), mine, MPI_DOUBLE, rank == 0 ? b.data() + c * n_ : nullptr, counts.data(), offsets.data(),
                MPI_DOUBLE, 0, comm_);
  }
  onRootForAll(comm_, [&] {
    if (cholesky_) cholesky_->solve(b.data(), solution.data(), static_cast<int>(k));
    if (klu2_) klu2_->solve(b, solution, n_, k);
  });
  MPI_Bcast(solution.data(), static_cast<int>(n_ * k), MPI_DOUBLE, 0, comm_);
}

void DirectSolver::solveOnRoot(const double* b, double* x, int k) const {
  // Only the Cholesky factors precondition (FactorsAsOperator); they live on rank 0.
  if (!cholesky_) throw std::logic_error("direct solver: solveOnRoot needs the Cholesky factors, on rank 0");
  cholesky_->solve(b, x, k);
}

void FactorsAsOperator::apply(const MultiVector& x, MultiVector& y, Teuchos::ETransp mode, double alpha, double beta) const {
  if (mode != Teuchos::NO_TRANS) throw std::logic_error("Cholesky preconditioner: only applied untransposed");
  const std::size_t n = map_->getNodeNumElements(), k = x.getNumVectors();
  b_.resize(n * k);
  solution_.resize(n * k);
  for (std::size_t c = 0; c < k; ++c) {
    const auto column = x.getData(c);
    std::copy(column.begin(), column.end(), b_.begin() + static_cast<std::ptrdiff_t>(c * n));
  }
  factors_.solveOnRoot(b_.data(), solution_.data(), static_cast<int>(k));
  for (std::size_t c = 0; c < k; ++c) {
    auto column = y.getDataNonConst(c);
    const double* z = solution_.data() + c * n;
    if (beta == 0.0)  // y may hold anything, NaN included: overwritten, as Tpetra's update does
      for (std::size_t i = 0; i < n; ++i) column[i] = alpha * z[i];
    else
      for (std::size_t i = 0; i < n; ++i) column[i] = alpha * z[i] + beta * column[i];
  }
}

}  // namespace mesofrac::coupling
