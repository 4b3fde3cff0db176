#include "factor_cost.hpp"

#include <stdexcept>

namespace mesofrac::coupling {

CholeskyFactorCost choleskyFactorCost(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns,
                                      const std::vector<int>& newOfOld) {
  const auto n = static_cast<std::size_t>(rows);
  if (rows < 0 || rowStart.size() != n + 1 || newOfOld.size() != n || rowStart.back() != columns.size())
    throw std::invalid_argument("Cholesky factor cost: inconsistent pattern or permutation");
  std::vector<int> oldOfNew(n, -1);
  for (std::size_t old = 0; old < n; ++old) {
    const int i = newOfOld[old];
    if (i < 0 || i >= rows || oldOfNew[static_cast<std::size_t>(i)] != -1)
      throw std::invalid_argument("Cholesky factor cost: not a permutation");
    oldOfNew[static_cast<std::size_t>(i)] = static_cast<int>(old);
  }
  // Row i of L (new numbering) holds the columns on the elimination-tree paths from each k < i
  // with A(i,k) != 0 up to i. A node without a parent yet gets i: the first row below it.
  std::vector<int> parent(n, -1), mark(n, -1);
  std::vector<long long> count(n, 1);  // entries per column of L, diagonal included
  for (int i = 0; i < rows; ++i) {
    mark[static_cast<std::size_t>(i)] = i;
    const auto old = static_cast<std::size_t>(oldOfNew[static_cast<std::size_t>(i)]);
    for (std::size_t p = rowStart[old]; p < rowStart[old + 1]; ++p) {
      int k = newOfOld[static_cast<std::size_t>(columns[p])];
      while (k < i && mark[static_cast<std::size_t>(k)] != i) {
        mark[static_cast<std::size_t>(k)] = i;
        ++count[static_cast<std::size_t>(k)];
        int& up = parent[static_cast<std::size_t>(k)];
        if (up == -1) up = i;
        k = up;
      }
    }
  }
  CholeskyFactorCost cost;
  for (long long c : count) {
    cost.entries += c;
    cost.flops += static_cast<double>(c) * static_cast<double>(c);
  }
  return cost;
}

}  // namespace mesofrac::coupling
