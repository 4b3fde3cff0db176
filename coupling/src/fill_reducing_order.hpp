#pragma once
// A fill-reducing ordering of a sparse symmetric matrix for its Cholesky factorization: Scotch's
// nested dissection of the graph of its blocks (a node's 6 DOFs stay together). Without it Tacho
// (built here without METIS) keeps the natural order, and the slab-by-slab numbering of a beam
// gave a dense trailing block of 8,441 rows and 191 GFLOP per factorization for 17,916 DOFs.
#include <cstddef>
#include <vector>

namespace mesofrac::coupling {

/// permutation[old row] = new row, for a matrix with rows in consecutive blocks of `blockSize`
/// (compressed rows, both triangles). Deterministic: the same permutation in every run (one
/// Scotch thread, its deterministic option, a fixed seed).
std::vector<int> nestedDissectionOrder(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns,
                                       int blockSize);

}  // namespace mesofrac::coupling
