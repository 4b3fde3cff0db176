#pragma once
// A fill-reducing ordering of a sparse symmetric matrix for its Cholesky factorization: METIS'
// nested dissection of the graph of its blocks (a node's 6 DOFs stay together). Without one Tacho
// (built here without METIS) keeps the natural order, and the slab-by-slab numbering of a beam
// gave a dense trailing block of 8,441 rows and 191 GFLOP per factorization for 17,916 DOFs.
// Scotch's default nested dissection, used before, left 16 % more factor entries and flops on
// Hoover Da and Ca (46.1 M against 38.3 M entries on Ca; doc/performance.md).
#include <cstddef>
#include <vector>

namespace mesofrac::coupling {

/// permutation[old row] = new row, for a matrix with rows in consecutive blocks of `blockSize`
/// (compressed rows, both triangles). Deterministic: the same permutation in every run (serial
/// METIS, a fixed seed).
std::vector<int> nestedDissectionOrder(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns,
                                       int blockSize);

}  // namespace mesofrac::coupling
