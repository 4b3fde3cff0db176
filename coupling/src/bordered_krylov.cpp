#include "bordered_krylov.hpp"

#include <BelosBlockGmresSolMgr.hpp>
#include <BelosLinearProblem.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cmath>
#include <numeric>
#include <stdexcept>

#include "direct_solver.hpp"

namespace mesofrac::coupling {

namespace {

using Map = Tpetra::Map<>;
using MultiVector = Tpetra::MultiVector<double>;
using Operator = Tpetra::Operator<double>;

double dot(const std::vector<double>& a, const double* b) { return std::inner_product(a.begin(), a.end(), b, 0.0); }

// y = alpha op(x) + beta y for an operator on the n + 1 unknowns (dq, dl), column by column.
template <class Apply>
void applyColumns(const MultiVector& x, MultiVector& y, double alpha, double beta, std::size_t n, std::vector<double>& out,
                  Apply&& apply) {
  for (std::size_t col = 0; col < x.getNumVectors(); ++col) {
    const auto in = x.getData(col);
    out.assign(n + 1, 0.0);
    apply(in.getRawPtr(), out.data());
    auto target = y.getDataNonConst(col);
    for (std::size_t i = 0; i <= n; ++i) target[i] = beta == 0.0 ? alpha * out[i] : alpha * out[i] + beta * target[i];
  }
}

class BorderedMatrix : public Operator {
 public:
  BorderedMatrix(Teuchos::RCP<const Map> map, const BorderedKrylovProblem& p)
      : map_(std::move(map)), p_(p), n_(p.f.size()), x_(p.k->getDomainMap(), 1), kx_(p.k->getRangeMap(), 1) {}
  Teuchos::RCP<const Map> getDomainMap() const override { return map_; }
  Teuchos::RCP<const Map> getRangeMap() const override { return map_; }
  void apply(const MultiVector& x, MultiVector& y, Teuchos::ETransp mode, double alpha, double beta) const override {
    if (mode != Teuchos::NO_TRANS) throw std::logic_error("bordered matrix: only applied untransposed");
    applyColumns(x, y, alpha, beta, n_, out_, [&](const double* in, double* out) {
      auto xq = x_.getDataNonConst(0);
      std::copy(in, in + n_, xq.getRawPtr());
      p_.k->apply(x_, kx_);
      const auto kx = kx_.getData(0);
      for (std::size_t i = 0; i < n_; ++i) out[i] = kx[i] - p_.f[i] * in[n_];
      out[n_] = p_.s * (dot(p_.c, in) + p_.cl * in[n_]);
    });
  }

 private:
  Teuchos::RCP<const Map> map_;
  const BorderedKrylovProblem& p_;
  std::size_t n_;
  mutable MultiVector x_, kx_;
  mutable std::vector<double> out_;
};

class BorderedPreconditioner : public Operator {
 public:
  BorderedPreconditioner(Teuchos::RCP<const Map> map, const BorderedKrylovProblem& p, const std::vector<double>& aF)
      : map_(std::move(map)), p_(p), aF_(aF), n_(p.f.size()), y_(n_), response_(dot(p.c, aF.data()) + p.cl) {
    if (!(std::fabs(response_) > 0) || !std::isfinite(response_))
      throw std::runtime_error("the control variable does not respond to the load (c . F^-1 f_ref + c_lambda = 0)");
  }
  Teuchos::RCP<const Map> getDomainMap() const override { return map_; }
  Teuchos::RCP<const Map> getRangeMap() const override { return map_; }
  void apply(const MultiVector& x, MultiVector& y, Teuchos::ETransp mode, double alpha, double beta) const override {
    if (mode != Teuchos::NO_TRANS) throw std::logic_error("bordered preconditioner: only applied untransposed");
    applyColumns(x, y, alpha, beta, n_, out_, [&](const double* in, double* out) {
      p_.factors->solveOnRoot(in, y_.data(), 1);
      const double nu = (in[n_] / p_.s - dot(p_.c, y_.data())) / response_;
      for (std::size_t i = 0; i < n_; ++i) out[i] = y_[i] + nu * aF_[i];
      out[n_] = nu;
    });
  }

 private:
  Teuchos::RCP<const Map> map_;
  const BorderedKrylovProblem& p_;
  const std::vector<double>& aF_;
  std::size_t n_;
  mutable std::vector<double> y_, out_;
  double response_;
};

}  // namespace

BorderedKrylovResult solveBorderedOnRoot(const BorderedKrylovProblem& p) {
  const std::size_t n = p.f.size();
  if (p.c.size() != n || p.r.size() != n || !p.factors || p.k.is_null() || p.k->getNodeNumRows() != n)
    throw std::logic_error("bordered Krylov solve: the sizes do not match");
  BorderedKrylovResult result;
  result.aF.assign(n, 0.0);
  p.factors->solveOnRoot(p.f.data(), result.aF.data(), 1);
  auto map = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(n + 1), 0, p.k->getRowMap()->getComm()));
  auto op = Teuchos::rcp(new BorderedMatrix(map, p));
  auto prec = Teuchos::rcp(new BorderedPreconditioner(map, p, result.aF));
  auto x = Teuchos::rcp(new MultiVector(map, 1));
  auto b = Teuchos::rcp(new MultiVector(map, 1));
  {
    auto column = b->getDataNonConst(0);
    std::copy(p.r.begin(), p.r.end(), column.begin());
    column[n] = p.s * p.rho;
  }
  auto problem = Teuchos::rcp(new Belos::LinearProblem<double, MultiVector, Operator>(op, x, b));
  problem->setRightPrec(prec);
  if (!problem->setProblem()) throw std::logic_error("bordered Krylov solve: Belos refused the problem");
  auto settings = Teuchos::rcp(new Teuchos::ParameterList);
  settings->set("Convergence Tolerance", p.tolerance);
  settings->set("Maximum Iterations", p.maxIterations);
  settings->set("Num Blocks", std::min(p.maxIterations, 200));
  settings->set("Implicit Residual Scaling", "Norm of RHS");
  settings->set("Explicit Residual Scaling", "Norm of RHS");
  settings->set("Flexible Gmres", p.flexible);
  Belos::BlockGmresSolMgr<double, MultiVector, Operator> solver(problem, settings);
  result.converged = solver.solve() == Belos::Converged;
  result.iterations = solver.getNumIters();
  const auto solution = x->getData(0);
  result.dq.assign(solution.begin(), solution.begin() + static_cast<std::ptrdiff_t>(n));
  result.dl = solution[n];
  // The constraint exactly (the Krylov residual left a little in it): along a_F, which moves the
  // equilibrium residual only by d (K - F) a_F.
  const double response = dot(p.c, result.aF.data()) + p.cl;
  const double d = (p.rho - dot(p.c, result.dq.data()) - p.cl * result.dl) / response;
  for (std::size_t i = 0; i < n; ++i) result.dq[i] += d * result.aF[i];
  result.dl += d;
  return result;
}

}  // namespace mesofrac::coupling
