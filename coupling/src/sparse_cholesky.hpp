#pragma once
// Sparse Cholesky factorization of a symmetric positive-definite matrix on one process, by
// ShyLU's Tacho (supernodal, with a nested-dissection ordering by Scotch). Used
// directly: the Amesos2 adapter of Trilinos 13.2 never calls Tacho's initialize() and crashes
// in its first factorization. Light header: Kokkos and Tacho stay in the .cpp.
// The factors may be kept in single precision (a preconditioner's: half the memory and memory
// traffic of the triangular solves, which are bound by it); the interface stays in double.
#include <cstddef>
#include <memory>
#include <vector>

#include "factor_cost.hpp"

namespace mesofrac::coupling {

class SparseCholesky {
 public:
  /// The pattern of the whole matrix (both triangles) in compressed rows, columns sorted per row,
  /// rows in blocks of `blockSize` (a node's DOFs) for the nested-dissection ordering; the
  /// symbolic factorization is done here, once.
  enum class Precision { Double, Single };
  SparseCholesky(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns, int blockSize,
                 bool verbose = false, Precision precision = Precision::Double);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// Numeric factorization of new values on the pattern (one per stored entry).
  void factorize(const std::vector<double>& values);
  /// Solves for `count` right-hand sides stored column after column (rows() values each).
  void solve(const double* rhs, double* solution, int count) const;
  /// Entries of the factor and flops of one numeric factorization, in the ordering used.
  const CholeskyFactorCost& cost() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mesofrac::coupling
