#include "fill_reducing_order.hpp"

#include <cstdint>
#include <cstdio>
// scotch.h needs the two C headers above.
#include <scotch/scotch.h>

#include <algorithm>
#include <stdexcept>

namespace mesofrac::coupling {

namespace {

// Scotch 7 is multi-threaded: with its default context the ordering of the same graph varied from
// run to run (about 1 run in 15 for the tiny beam's 481 nodes, with a fixed random seed), and
// with it the Cholesky factors at round-off, so that identical runs and resumed runs drifted apart
// (1e-13 at the first step, 1e-9 after a snap-back). Ordering in a context of one thread, with
// the deterministic option and a fixed seed, gives the same permutation every time.
int orderDeterministically(SCOTCH_Graph& graph, std::vector<SCOTCH_Num>& permutation, std::vector<SCOTCH_Num>& inverse) {
  SCOTCH_Context context;
  if (SCOTCH_contextInit(&context) != 0) return 1;
  int status = SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMDETERMINISTIC, 1);
  if (status == 0) status = SCOTCH_contextOptionSetNum(&context, SCOTCH_OPTIONNUMRANDOMFIXEDSEED, 1);
  if (status == 0) status = SCOTCH_contextThreadSpawn(&context, 1, nullptr);
  if (status == 0) {
    SCOTCH_contextRandomSeed(&context, 20150101);
    SCOTCH_contextRandomReset(&context);
    SCOTCH_Graph bound;
    SCOTCH_graphInit(&bound);
    status = SCOTCH_contextBindGraph(&context, &graph, &bound);
    if (status == 0) {
      SCOTCH_Strat strategy;
      SCOTCH_stratInit(&strategy);
      status = SCOTCH_graphOrder(&bound, &strategy, permutation.data(), inverse.data(), nullptr, nullptr, nullptr);
      SCOTCH_stratExit(&strategy);
    }
    SCOTCH_graphExit(&bound);
  }
  SCOTCH_contextExit(&context);
  return status;
}

}  // namespace

std::vector<int> nestedDissectionOrder(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns,
                                       int blockSize) {
  if (blockSize <= 0 || rows % blockSize != 0) throw std::invalid_argument("ordering: rows are not whole blocks");
  const int blocks = rows / blockSize;
  // Block graph without self loops, symmetric because the matrix pattern is.
  std::vector<SCOTCH_Num> start{0}, adjacent;
  std::vector<int> row;
  for (int b = 0; b < blocks; ++b) {
    row.clear();
    for (int d = 0; d < blockSize; ++d) {
      const auto r = static_cast<std::size_t>(b * blockSize + d);
      for (std::size_t k = rowStart[r]; k < rowStart[r + 1]; ++k)
        if (columns[k] / blockSize != b) row.push_back(columns[k] / blockSize);
    }
    std::sort(row.begin(), row.end());
    row.erase(std::unique(row.begin(), row.end()), row.end());
    adjacent.insert(adjacent.end(), row.begin(), row.end());
    start.push_back(static_cast<SCOTCH_Num>(adjacent.size()));
  }
  SCOTCH_Graph graph;
  std::vector<SCOTCH_Num> permutation(static_cast<std::size_t>(blocks)), inverse(static_cast<std::size_t>(blocks));
  if (SCOTCH_graphInit(&graph) != 0) throw std::runtime_error("ordering: SCOTCH_graphInit failed");
  int status = SCOTCH_graphBuild(&graph, 0, blocks, start.data(), start.data() + 1, nullptr, nullptr,
                                 static_cast<SCOTCH_Num>(adjacent.size()), adjacent.data(), nullptr);
  if (status == 0) status = SCOTCH_graphCheck(&graph);
  if (status == 0) status = orderDeterministically(graph, permutation, inverse);
  SCOTCH_graphExit(&graph);
  if (status != 0) throw std::runtime_error("ordering: Scotch's nested dissection failed");
  std::vector<int> order(static_cast<std::size_t>(rows));
  for (int b = 0; b < blocks; ++b)
    for (int d = 0; d < blockSize; ++d) order[static_cast<std::size_t>(b * blockSize + d)] = blockSize * permutation[static_cast<std::size_t>(b)] + d;
  return order;
}

}  // namespace mesofrac::coupling
