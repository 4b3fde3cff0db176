#include "bordered_group.hpp"

#include "forcing_terms.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mesofrac::coupling {

void StepProblem::ensureTrial(const Eigen::VectorXd& q) {
  if (trialValid_ && trialOf_.size() == q.size() && trialOf_ == q) return;
  model.updateTrial(q, system.localElements());  // from the committed states, whatever the trial ones were
  trialOf_ = q;
  trialValid_ = true;
}

void StepProblem::ensureJacobian(const Eigen::VectorXd& q) {
  ensureTrial(q);
  if (jacobianValid_ && jacobianOf_ == q) return;
  if (model.stiffnessKind() == StiffnessKind::Tangent && system.takesPreconditioner()) {
    // GMRES+Cholesky preconditions the tangent with the secant at the same iterate (SPD).
    model.setStiffnessKind(StiffnessKind::Secant);
    system.assemblePreconditioner(model);
    model.setStiffnessKind(StiffnessKind::Tangent);
  }
  system.assemble(model);
  jacobianOf_ = q;
  jacobianValid_ = true;
}

BorderedGroup::BorderedGroup(StepProblem& problem, const Eigen::VectorXd& q, double lambda)
    : problem_(problem),
      x_(Teuchos::rcp(new BorderedVector(q, lambda))),
      f_(Teuchos::rcp(new BorderedVector(Eigen::VectorXd::Zero(q.size()), 0.0))),
      newton_(Teuchos::rcp(new BorderedVector(Eigen::VectorXd::Zero(q.size()), 0.0))),
      gradient_(Teuchos::rcp(new BorderedVector(Eigen::VectorXd::Zero(q.size()), 0.0))) {}

NOX::Abstract::Group& BorderedGroup::operator=(const NOX::Abstract::Group& source) {
  copyFrom(dynamic_cast<const BorderedGroup&>(source));
  return *this;
}

void BorderedGroup::copyFrom(const BorderedGroup& g) {
  *x_ = *g.x_;
  *f_ = *g.f_;
  *newton_ = *g.newton_;
  systemResidual_ = g.systemResidual_;
  relativeResidual_ = g.relativeResidual_;
  appliedNorm_ = g.appliedNorm_;
  relativeConstraint_ = g.relativeConstraint_;
  isF_ = g.isF_;
  isJacobian_ = g.isJacobian_;
  isNewton_ = g.isNewton_;
}

Teuchos::RCP<NOX::Abstract::Group> BorderedGroup::clone(NOX::CopyType type) const {
  auto g = Teuchos::rcp(new BorderedGroup(problem_, x_->q(), x_->lambda()));
  if (type == NOX::DeepCopy) g->copyFrom(*this);
  return g;
}

void BorderedGroup::setX(const NOX::Abstract::Vector& y) {
  *x_ = y;
  resetFlags();
}

void BorderedGroup::computeX(const NOX::Abstract::Group& grp, const NOX::Abstract::Vector& d, double step) {
  *x_ = dynamic_cast<const BorderedGroup&>(grp).getX();
  x_->update(step, d, 1.0);
  resetFlags();
}

NOX::Abstract::Group::ReturnType BorderedGroup::computeF() {
  if (isF_) return Ok;
  StepProblem& p = problem_;
  const DofLayout& layout = p.system.layout();
  const Eigen::VectorXd& q = x_->q();
  const double lambda = x_->lambda();
  p.ensureTrial(q);
  // Each node's forces from the rank that owns it, which assembles every element touching it, in
  // element order; the reduction adds exact zeros to them. So the forces (and with them the path)
  // are the same bit for bit on any number of ranks, as the matrix rows are.
  Eigen::VectorXd internal = layout.pad(p.model.internalForces(q, p.system.localElements()));
  int rank = 0;
  MPI_Comm_rank(p.comm, &rank);
  for (std::size_t node = 0; node < layout.nodeCount(); ++node)
    if (layout.rankOfNode(static_cast<int>(node)) != rank) internal.segment(static_cast<Eigen::Index>(6 * node), 6).setZero();
  MPI_Allreduce(MPI_IN_PLACE, internal.data(), static_cast<int>(internal.size()), MPI_DOUBLE, MPI_SUM, p.comm);
  const Eigen::VectorXd applied = lambda * p.fRef + p.gravity * p.fGrav;
  systemResidual_ = internal - applied;
  // F_q on the free equations only (reactions at supports and slave rows are not out-of-balance).
  Eigen::VectorXd equations = layout.toEquations(systemResidual_);
  for (Eigen::Index i = 0; i < equations.size(); ++i)
    if (layout.isIdentityRow(i)) equations[i] = 0;
  p.system.removeHeldMechanismLoads(equations);
  f_->q() = std::move(equations);
  f_->lambda() = p.loadControl ? lambda - p.target : p.constraintScale * (p.control(q) + p.loadCoefficient * lambda - p.target);
  const double appliedNorm = std::max({layout.freeNorm(applied), p.referenceNorm, 1e-300});
  appliedNorm_ = appliedNorm;
  relativeResidual_ = f_->q().norm() / appliedNorm;
  relativeConstraint_ = std::fabs(f_->lambda()) / appliedNorm;
  isF_ = true;
  return Ok;
}

NOX::Abstract::Group::ReturnType BorderedGroup::computeJacobian() {
  if (isJacobian_) return Ok;
  try {
    problem_.ensureJacobian(x_->q());
  } catch (const std::exception& e) {
    problem_.linearFailure = std::string("the assembly failed: ") + e.what();
    return Failed;
  }
  isJacobian_ = true;
  return Ok;
}

bool BorderedGroup::loadIncrement(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double& dl) const {
  StepProblem& p = problem_;
  if (p.loadControl) {
    dl = p.target - x_->lambda();
    return true;
  }
  // (c . a + c_l) vanishes where the step cannot move the constraint: a control variable that
  // does not respond to the load, or energy release control on an undamaged secant.
  const double response = p.control(a) + p.loadCoefficient;
  if (!(std::fabs(response) > 1e-12 * (std::fabs(p.control(a)) + std::fabs(p.loadCoefficient)) + 1e-300)) {
    p.linearFailure = "the control variable does not respond to the load (c . K^-1 f_ref + c_lambda = 0)";
    dl = std::numeric_limits<double>::quiet_NaN();
    return false;
  }
  // The constraint holds exactly for the direction b + dl a whatever the solves' errors: only the
  // equilibrium sees them, as r_b + dl r_a.
  dl = (p.target - p.control(x_->q()) - p.loadCoefficient * x_->lambda() - p.control(b)) / response;
  return true;
}

LinearSolveReport BorderedGroup::solveInexactly(Eigen::VectorXd& a, Eigen::VectorXd& b, double& dl) const {
  // The tolerances of ForcingTerms. dl is estimated with the last a (K^-1 f_ref of the previous
  // iteration, which also starts a's solve) and checked afterwards: a solve that proves too loose
  // for the actual dl goes on from where it stopped.
  StepProblem& p = problem_;
  const ForcingTerms forcing(p.linearForcing, p.tolerance, appliedNorm_, std::max(p.system.layout().freeNorm(p.fRef), 1e-300));
  std::vector<Eigen::VectorXd> bs = {b};
  LinearSolveReport report = p.system.solve({-systemResidual_}, {0.0}, bs, {forcing.residualColumn(relativeResidual_)});
  b = bs[0];
  double estimate = 0;
  if (!loadIncrement(p.lastLoadSolution, b, estimate)) {
    dl = estimate;  // NaN: the caller fails with loadIncrement's reason
    return report;
  }
  std::vector<Eigen::VectorXd> as = {p.lastLoadSolution};
  auto addLoadSolve = [&](double columnTolerance) {
    const LinearSolveReport r = p.system.solve({p.fRef}, {0.0}, as, {columnTolerance});
    report.iterations += r.iterations;
    report.factorizations += r.factorizations;
    report.converged = report.converged && r.converged;
  };
  const double used = forcing.loadColumn(estimate);
  addLoadSolve(used);
  if (loadIncrement(as[0], b, dl) && forcing.tooLoose(used, dl)) {
    addLoadSolve(forcing.loadColumn(dl));
    loadIncrement(as[0], b, dl);
  }
  a = as[0];
  return report;
}

bool BorderedGroup::solveDirection(Eigen::VectorXd& a, Eigen::VectorXd& b, double& dl, LinearSolveReport& report) const {
  StepProblem& p = problem_;
  const Eigen::VectorXd& q = x_->q();
  // An out-of-balance far below the tolerance (round-off after a converged step) is not solved
  // for: its correction is negligible, and CG preconditioned by MueLu was seen to break down on
  // such round-off right-hand sides (non-positive <r, M r>).
  const bool negligible = relativeResidual_ <= 1e-3 * p.tolerance;
  const bool inexact = p.linearForcing > 0 && !negligible && p.lastLoadSolution.size() == q.size();
  if (inexact && !p.loadControl && p.system.solvesBordered()) {
    // One Krylov solve of the bordered system; returned as the two-solve form's a (the factors'
    // F^-1 f_ref) and b = dq - dl a, so that b + dl a is the direction.
    const double rho = p.target - p.control(q) - p.loadCoefficient * x_->lambda();
    const ForcingTerms forcing(p.linearForcing, p.tolerance, appliedNorm_, std::max(p.system.layout().freeNorm(p.fRef), 1e-300));
    Eigen::VectorXd dq;
    report = p.system.solveBordered(p.fRef, -systemResidual_, p.control, p.loadCoefficient, p.constraintScale, rho,
                                    forcing.residualColumn(relativeResidual_), dq, dl, a);
    b = dq - dl * a;
    return std::isfinite(dl);
  }
  if (inexact) {
    report = solveInexactly(a, b, dl);
    return std::isfinite(dl);  // loadIncrement said why not
  }
  std::vector<Eigen::VectorXd> loads = {p.fRef}, solutions;
  if (!negligible) loads.push_back(-systemResidual_);
  if (p.lastLoadSolution.size() == q.size()) {
    solutions = {p.lastLoadSolution};
    if (!negligible) solutions.push_back(b);
  }
  report = p.system.solve(loads, std::vector<double>(loads.size(), 0.0), solutions);
  a = solutions[0];
  b = negligible ? Eigen::VectorXd::Zero(q.size()) : solutions[1];
  return loadIncrement(a, b, dl);
}

std::vector<char> BorderedGroup::unloadedBy(const Eigen::VectorXd& dq) const {
  StepProblem& p = problem_;
  const Eigen::VectorXd& q = x_->q();
  const auto& local = p.system.localElements();
  std::vector<char> growsAtQ(p.model.contactCount(), 0), unloaded(p.model.contactCount(), 0);
  p.ensureTrial(q);
  for (std::size_t e : local)
    if (p.model.isContact(e)) growsAtQ[e] = p.model.damageGrows(e);
  p.ensureTrial(q + dq);
  int any = 0;
  for (std::size_t e : local)
    if (p.model.isContact(e) && growsAtQ[e] && !p.model.damageGrows(e)) unloaded[e] = 1, any = 1;
  p.ensureTrial(q);
  // Every rank decides the same contacts for the elements it shares (the same q); whether to
  // solve again must be decided together.
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_MAX, p.comm);
  if (!any) unloaded.clear();
  return unloaded;
}

NOX::Abstract::Group::ReturnType BorderedGroup::computeNewton(Teuchos::ParameterList&) {
  if (isNewton_) return Ok;
  if (computeF() != Ok || computeJacobian() != Ok) return Failed;
  StepProblem& p = problem_;
  const Eigen::VectorXd& q = x_->q();
  Eigen::VectorXd a, b = Eigen::VectorXd::Zero(q.size());
  double dl = 0;
  LinearSolveReport report;
  try {
    p.ensureJacobian(q);  // another group may have assembled since computeJacobian
    if (!solveDirection(a, b, dl, report)) {
      p.linearIterations += report.iterations;
      return Failed;
    }
    // A softening contact that the direction unloads follows its secant, not the tangent: from
    // a start next to such a kink the full step lands far off, and the next one comes back (a
    // period-2 cycle, the tiny beam's barrier). Take those contacts by their secant and solve again.
    const bool tangent = p.model.stiffnessKind() == StiffnessKind::Tangent;
    std::vector<char> assumed;
    // However this direction ends (solved, failed or thrown), the next assembly is the plain tangent.
    struct PlainTangentAfterwards {
      StepProblem& problem;
      const std::vector<char>& assumed;
      ~PlainTangentAfterwards() {
        if (assumed.empty()) return;
        problem.model.setUnloadingContacts({});
        problem.invalidateJacobian();
      }
    } restore{p, assumed};
    for (int check = 0; tangent && check < p.unloadingChecks && report.converged; ++check) {
      std::vector<char> unloaded = unloadedBy(b + dl * a);
      if (unloaded == assumed) break;
      assumed = std::move(unloaded);
      p.model.setUnloadingContacts(assumed);
      p.invalidateJacobian();
      p.ensureJacobian(q);
      p.lastLoadSolution = a;
      p.linearIterations += report.iterations;
      ++p.unloadingResolves;
      if (!solveDirection(a, b, dl, report)) {
        p.linearIterations += report.iterations;
        return Failed;
      }
    }
  } catch (const std::exception& e) {
    p.linearFailure = std::string("the linear solver failed: ") + e.what();
    return Failed;
  }
  p.linearIterations += report.iterations;
  newton_->q() = b + dl * a;
  newton_->lambda() = dl;
  p.lastLoadSolution = a;
  if (!newton_->q().allFinite() || !std::isfinite(dl)) {
    p.linearFailure = "the Newton direction is not finite";
    return Failed;
  }
  isNewton_ = true;
  if (!report.converged) {
    p.linearFailure = "the linear solver did not converge";
    return p.stopOnLinearFailure ? Failed : NotConverged;
  }
  return Ok;
}

}  // namespace mesofrac::coupling
