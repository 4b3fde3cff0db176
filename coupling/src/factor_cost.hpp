#pragma once
// What a Cholesky factorization of a sparse symmetric matrix in a given ordering costs, from its
// structure alone: the entries of the factor L and the flops of the numeric factorization, by
// Liu's row-subtree traversal of the elimination tree (O(entries of L), no values). The solvers
// use it to weigh a new factorization against the Krylov iterations that older factors cost, a
// rule that must not depend on timings so that a run is the same in every repetition.
#include <cstddef>
#include <vector>

namespace mesofrac::coupling {

struct CholeskyFactorCost {
  long long entries = 0;  // of L, diagonal included
  double flops = 0;       // numeric factorization: sum over columns of (entries in the column)^2
};

/// The matrix: compressed rows of both triangles (rows x rows); newOfOld: the symmetric
/// permutation (new row of each old row) the factorization uses.
CholeskyFactorCost choleskyFactorCost(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns,
                                      const std::vector<int>& newOfOld);

}  // namespace mesofrac::coupling
