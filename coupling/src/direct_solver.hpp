#pragma once
// A direct solver of a distributed Tpetra matrix on a serial copy on rank 0, solutions sent back
// to every rank: Tacho's sparse Cholesky (SparseCholesky, symmetric positive-definite matrices)
// or Amesos2 KLU2 (the elastic tests only). The symbolic factorization is done once (the graph
// never changes); refactor() gathers the new values and factorizes them again.
// (On the distributed matrix, Amesos2 KLU2 of Trilinos 13.2 returned solutions with a large
// residual on 2 ranks here, directly and through Stratimikos; on one rank it is exact.)
// Internal to the coupling library: includes Tpetra, and its .cpp includes Amesos2 (never CGAL).
#include <mpi.h>

#include <Tpetra_CrsMatrix_decl.hpp>
#include <Tpetra_MultiVector_decl.hpp>

#include <cstddef>
#include <memory>
#include <vector>

#include "factor_cost.hpp"

namespace mesofrac::coupling {

class SparseCholesky;

// Collects the owned rows of a distributed matrix on rank 0 in compressed rows with global,
// sorted columns, in global row order (the ranks own consecutive slabs of rows). The pattern
// and each entry's place in the matrix's values are found once: values() then only copies and sends.
class GatheredPattern {
 public:
  GatheredPattern(const Tpetra::CrsMatrix<double>& matrix, MPI_Comm comm);
  /// The matrix's current values in the gathered order (on rank 0; empty elsewhere). Collective.
  std::vector<double> values(const Tpetra::CrsMatrix<double>& matrix) const;
  /// On rank 0: row starts and columns of the whole matrix.
  const std::vector<std::size_t>& rowStart() const { return rowStart_; }
  const std::vector<int>& columns() const { return columns_; }

 private:
  MPI_Comm comm_;
  std::vector<std::size_t> positions_;  // the owned entries, row by row in column order: their places in the CSR values
  int ownedEntries_ = 0;
  std::vector<int> entryCounts_, entryOffsets_;  // per rank (rank 0)
  std::vector<std::size_t> rowStart_{0};
  std::vector<int> columns_;
};

class DirectSolver {
 public:
  /// `pattern`: the matrix's gathered pattern if the caller has one already (else it is gathered here).
  /// `singleFactors`: Cholesky factors kept in single precision (a preconditioner's, never a direct solve's).
  DirectSolver(const Tpetra::CrsMatrix<double>& matrix, MPI_Comm comm, bool cholesky,
               std::shared_ptr<const GatheredPattern> pattern = nullptr, bool verbose = false, bool keepValues = false,
               bool singleFactors = false);
  /// Cholesky factors of gathered `values` (rank 0; in `pattern`'s order, as factoredValues() gave
  /// them) instead of the matrix's own: a resumed run's factors, bit for bit those it had.
  DirectSolver(const Tpetra::CrsMatrix<double>& matrix, MPI_Comm comm, std::shared_ptr<const GatheredPattern> pattern,
               const std::vector<double>& values, bool verbose = false, bool singleFactors = false);
  ~DirectSolver();
  DirectSolver(const DirectSolver&) = delete;
  DirectSolver& operator=(const DirectSolver&) = delete;

  /// Factorizes the matrix's new values (same graph as at construction). Collective.
  void refactor(const Tpetra::CrsMatrix<double>& matrix);
  /// x = A^-1 rhs for every column, on every rank: n values per column in global row order. Collective.
  void solve(const Tpetra::MultiVector<double>& rhs, std::vector<double>& x) const;
  /// On rank 0 alone (no communication), Cholesky factors only: x = A^-1 b for k columns of n values each.
  void solveOnRoot(const double* b, double* x, int k) const;
  /// Cholesky only, on every rank: the factor's entries and one numeric factorization's flops.
  const CholeskyFactorCost& factorCost() const { return factorCost_; }
  /// Entries of the whole matrix.
  long long matrixEntries() const { return matrixEntries_; }
  /// Cholesky only, on rank 0 (empty elsewhere), when kept (keepValues; always for factors made from
  /// given values): the gathered values of the last factorization.
  const std::vector<double>& factoredValues() const { return factoredValues_; }

 private:
  struct Klu2;
  MPI_Comm comm_;
  std::size_t n_ = 0;
  std::shared_ptr<const GatheredPattern> pattern_;
  std::unique_ptr<SparseCholesky> cholesky_;  // rank 0
  std::unique_ptr<Klu2> klu2_;                // rank 0
  CholeskyFactorCost factorCost_;
  long long matrixEntries_ = 0;
  bool keepValues_ = false;
  bool singleFactors_ = false;  // Cholesky factors in single precision (a preconditioner's)
  std::vector<double> factoredValues_;  // rank 0, Cholesky, keepValues_
  void factorizeOnRoot(const std::vector<double>& values, bool cholesky, bool verbose);
};

// The inverse of factorized matrix as a Tpetra operator on rank 0's serial map (all rows there):
// the preconditioner of the Krylov solvers with Cholesky factors, which iterate on rank 0 alone
// (the factors may be those of an earlier matrix).
class FactorsAsOperator : public Tpetra::Operator<double> {
 public:
  using Map = Tpetra::Map<>;
  FactorsAsOperator(Teuchos::RCP<const Map> map, const DirectSolver& factors) : map_(std::move(map)), factors_(factors) {}
  Teuchos::RCP<const Map> getDomainMap() const override { return map_; }
  Teuchos::RCP<const Map> getRangeMap() const override { return map_; }
  void apply(const Tpetra::MultiVector<double>& x, Tpetra::MultiVector<double>& y, Teuchos::ETransp mode = Teuchos::NO_TRANS,
             double alpha = 1.0, double beta = 0.0) const override;

 private:
  Teuchos::RCP<const Map> map_;
  const DirectSolver& factors_;
  mutable std::vector<double> b_, solution_;  // kept between applications (fresh ones page-faulted every time)
};

}  // namespace mesofrac::coupling
