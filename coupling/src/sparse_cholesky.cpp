#include "sparse_cholesky.hpp"

#include "fill_reducing_order.hpp"

#include <Tacho.hpp>
#include <Tacho_Driver.hpp>

#include <cstdlib>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

namespace {
using Device = Kokkos::Device<Kokkos::DefaultHostExecutionSpace, Kokkos::HostSpace>;
using Driver = Tacho::Driver<double, Device>;
}  // namespace

struct SparseCholesky::Impl {
  int rows = 0;
  Driver::size_type_array rowStart;
  Driver::ordinal_type_array columns;
  Driver::value_type_array values;
  mutable Driver driver;
  bool factorized = false;
  CholeskyFactorCost cost;
};

SparseCholesky::SparseCholesky(int rows, const std::vector<std::size_t>& rowStart, const std::vector<int>& columns, int blockSize,
                               bool verbose)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  if (rows <= 0 || rowStart.size() != static_cast<std::size_t>(rows) + 1 || rowStart.back() != columns.size())
    throw std::invalid_argument("sparse Cholesky: inconsistent compressed-row pattern");
  s.rows = rows;
  s.rowStart = Driver::size_type_array("row start", rowStart.size());
  s.columns = Driver::ordinal_type_array("columns", columns.size());
  s.values = Driver::value_type_array("values", columns.size());
  for (std::size_t i = 0; i < rowStart.size(); ++i) s.rowStart(i) = rowStart[i];
  for (std::size_t i = 0; i < columns.size(); ++i) s.columns(i) = columns[i];
  s.driver.setMatrixType(2, true);  // symmetric, positive definite: Cholesky
  s.driver.setVerbose(verbose ? 1 : 0);
  const std::vector<int> order = nestedDissectionOrder(rows, rowStart, columns, blockSize);
  s.cost = choleskyFactorCost(rows, rowStart, columns, order);
  Driver::ordinal_type_array permutation("permutation", order.size()), inverse("inverse permutation", order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    permutation(i) = order[i];
    inverse(order[i]) = static_cast<int>(i);
  }
  // Tacho's analyze(perm, peri) wants new-to-old first: measured on a Da beam, 6.6 M factor entries
  // and 3.4 GFLOP this way, 41.6 M the other way round (12.5 M in the natural order).
  if (s.driver.analyze(rows, s.rowStart, s.columns, inverse, permutation) != 0)
    throw std::runtime_error("sparse Cholesky: Tacho's analysis failed");
  if (s.driver.initialize() != 0) throw std::runtime_error("sparse Cholesky: Tacho's initialization failed");
}

SparseCholesky::~SparseCholesky() {
  if (impl_) impl_->driver.release();
}

void SparseCholesky::factorize(const std::vector<double>& values) {
  Impl& s = *impl_;
  if (values.size() != s.values.extent(0)) throw std::invalid_argument("sparse Cholesky: one value per stored entry");
  for (std::size_t i = 0; i < values.size(); ++i) s.values(i) = values[i];
  if (s.driver.factorize(s.values) != 0) throw std::runtime_error("sparse Cholesky: Tacho's factorization failed");
  s.factorized = true;
}

void SparseCholesky::solve(const double* rhs, double* solution, int count) const {
  const Impl& s = *impl_;
  if (!s.factorized) throw std::logic_error("sparse Cholesky: solve before factorize");
  Driver::value_type_matrix b("b", static_cast<std::size_t>(s.rows), static_cast<std::size_t>(count));
  Driver::value_type_matrix x("x", static_cast<std::size_t>(s.rows), static_cast<std::size_t>(count));
  Driver::value_type_matrix work("t", static_cast<std::size_t>(s.rows), static_cast<std::size_t>(count));
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < s.rows; ++i) b(i, c) = rhs[static_cast<std::size_t>(c) * static_cast<std::size_t>(s.rows) + static_cast<std::size_t>(i)];
  if (s.driver.solve(x, b, work) != 0) throw std::runtime_error("sparse Cholesky: Tacho's solve failed");
  for (int c = 0; c < count; ++c)
    for (int i = 0; i < s.rows; ++i) solution[static_cast<std::size_t>(c) * static_cast<std::size_t>(s.rows) + static_cast<std::size_t>(i)] = x(i, c);
}

const CholeskyFactorCost& SparseCholesky::cost() const { return impl_->cost; }

}  // namespace mesofrac::coupling
