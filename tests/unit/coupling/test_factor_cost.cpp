// The Cholesky factor's structure from the elimination tree, against exact counts of small
// patterns and against elimination done by hand (sets of neighbours) on random patterns.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <set>
#include <vector>

#include "factor_cost.hpp"

using mesofrac::coupling::CholeskyFactorCost;
using mesofrac::coupling::choleskyFactorCost;

namespace {

struct Pattern {
  int n = 0;
  std::vector<std::set<int>> rows;  // both triangles and the diagonal
  explicit Pattern(int size) : n(size), rows(static_cast<std::size_t>(size)) {
    for (int i = 0; i < n; ++i) rows[static_cast<std::size_t>(i)].insert(i);
  }
  void connect(int a, int b) {
    rows[static_cast<std::size_t>(a)].insert(b);
    rows[static_cast<std::size_t>(b)].insert(a);
  }
  CholeskyFactorCost cost(const std::vector<int>& newOfOld) const {
    std::vector<std::size_t> start{0};
    std::vector<int> columns;
    for (const auto& r : rows) {
      columns.insert(columns.end(), r.begin(), r.end());
      start.push_back(columns.size());
    }
    return choleskyFactorCost(n, start, columns, newOfOld);
  }
  // Gaussian elimination on the graph: eliminating a vertex joins its later neighbours.
  CholeskyFactorCost byElimination(const std::vector<int>& newOfOld) const {
    std::vector<std::set<int>> g(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
      for (int j : rows[static_cast<std::size_t>(i)])
        if (j != i) g[static_cast<std::size_t>(newOfOld[static_cast<std::size_t>(i)])].insert(newOfOld[static_cast<std::size_t>(j)]);
    CholeskyFactorCost cost;
    for (int k = 0; k < n; ++k) {
      std::vector<int> later;
      for (int j : g[static_cast<std::size_t>(k)])
        if (j > k) later.push_back(j);
      for (int a : later)
        for (int b : later)
          if (a != b) g[static_cast<std::size_t>(a)].insert(b);
      const double column = static_cast<double>(later.size() + 1);
      cost.entries += static_cast<long long>(later.size() + 1);
      cost.flops += column * column;
    }
    return cost;
  }
};

std::vector<int> identity(int n) {
  std::vector<int> p(static_cast<std::size_t>(n));
  std::iota(p.begin(), p.end(), 0);
  return p;
}

}  // namespace

TEST(CholeskyFactorCost, DenseMatrixFillsTheLowerTriangle) {
  Pattern dense(5);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < i; ++j) dense.connect(i, j);
  const CholeskyFactorCost cost = dense.cost(identity(5));
  EXPECT_EQ(cost.entries, 15);
  EXPECT_DOUBLE_EQ(cost.flops, 25 + 16 + 9 + 4 + 1);
}

TEST(CholeskyFactorCost, TridiagonalMatrixHasNoFill) {
  Pattern chain(10);
  for (int i = 1; i < 10; ++i) chain.connect(i, i - 1);
  const CholeskyFactorCost cost = chain.cost(identity(10));
  EXPECT_EQ(cost.entries, 19);
  EXPECT_DOUBLE_EQ(cost.flops, 9 * 4 + 1);
}

TEST(CholeskyFactorCost, ArrowFillsWhenItsHubComesFirstOnly) {
  const int n = 8;
  Pattern arrow(n);
  for (int i = 1; i < n; ++i) arrow.connect(0, i);
  EXPECT_EQ(arrow.cost(identity(n)).entries, n * (n + 1) / 2);
  std::vector<int> hubLast(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) hubLast[static_cast<std::size_t>(i)] = (i + n - 1) % n;  // old 0 -> new n-1
  EXPECT_EQ(arrow.cost(hubLast).entries, 2 * n - 1);
}

TEST(CholeskyFactorCost, MatchesEliminationOnRandomPatternsAndOrders) {
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 30 + trial * 3;
    Pattern p(n);
    std::uniform_int_distribution<int> vertex(0, n - 1);
    for (int e = 0; e < 2 * n; ++e) {
      const int a = vertex(random), b = vertex(random);
      if (a != b) p.connect(a, b);
    }
    std::vector<int> order = identity(n);
    std::shuffle(order.begin(), order.end(), random);
    const CholeskyFactorCost tree = p.cost(order), hand = p.byElimination(order);
    EXPECT_EQ(tree.entries, hand.entries) << "trial " << trial;
    EXPECT_DOUBLE_EQ(tree.flops, hand.flops) << "trial " << trial;
  }
}

TEST(CholeskyFactorCost, RejectsAnInconsistentPermutation) {
  Pattern p(3);
  EXPECT_THROW(p.cost({0, 0, 1}), std::invalid_argument);
  EXPECT_THROW(p.cost({0, 1}), std::invalid_argument);
}
