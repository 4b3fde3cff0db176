#include "mesofrac/coupling/path_following.hpp"

#include <NOX_Solver_Factory.H>
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Combo.H>
#include <NOX_StatusTest_FiniteValue.H>
#include <NOX_StatusTest_MaxIters.H>
#include <NOX_Utils.H>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "balance_status_test.hpp"
#include "bordered_group.hpp"

namespace mesofrac::coupling {

namespace {

Teuchos::RCP<Teuchos::ParameterList> noxParameters(const PathSettings& settings) {
  auto p = Teuchos::rcp(new Teuchos::ParameterList("NOX"));
  p->set("Nonlinear Solver", "Line Search Based");
  // MESOFRAC_NOX_VERBOSE=1: NOX prints ||F|| and the status tests at every Newton iteration.
  p->sublist("Printing").set("Output Information", std::getenv("MESOFRAC_NOX_VERBOSE")
                                                       ? NOX::Utils::Error + NOX::Utils::OuterIteration + NOX::Utils::OuterIterationStatusTest
                                                       : NOX::Utils::Error);
  p->sublist("Direction").set("Method", "Newton");
  // An inexactly solved Newton system still gives a usable direction; the balance test decides.
  p->sublist("Direction").sublist("Newton").set("Rescue Bad Newton Solve", true);
  Teuchos::ParameterList& search = p->sublist("Line Search");
  if (settings.lineSearch == LineSearchKind::Backtrack) {
    search.set("Method", "Backtrack");
    // Halve the step until ||F|| decreases; after 8 halvings take the full step (the secant
    // direction need not be a descent direction of ||F||).
    search.sublist("Backtrack").set("Max Iters", 8);
    search.sublist("Backtrack").set("Recovery Step", 1.0);
  } else {
    search.set("Method", "Full Step");
  }
  return p;
}

}  // namespace

PathFollowing::PathFollowing(FractureModel& model, LinearSystem& system, Eigen::VectorXd referenceLoad,
                             Eigen::VectorXd gravityLoad, ControlKind kind, LinearFunctional control, PathSettings settings,
                             MPI_Comm comm)
    : model_(model), system_(system), fRef_(std::move(referenceLoad)), fGrav_(std::move(gravityLoad)), kind_(kind),
      control_(std::move(control)), settings_(settings), comm_(comm), q_(Eigen::VectorXd::Zero(system.layout().equationCount())) {
  model_.setStiffnessKind(settings_.stiffness);
}

EnergySums PathFollowing::globalEnergies(const Eigen::VectorXd& q) const {
  const EnergySums local = model_.energies(q, system_.countedElements());
  double v[2] = {local.elastic, local.dissipated};
  MPI_Allreduce(MPI_IN_PLACE, v, 2, MPI_DOUBLE, MPI_SUM, comm_);
  return {v[0], v[1]};
}

StepOutcome PathFollowing::iterate(double target, double gravity, bool loadControl, int maxIterations) {
  const auto& local = system_.localElements();
  model_.revert(local);
  StepOutcome out;
  StepProblem problem(model_, system_, fRef_, fGrav_, control_, comm_);
  problem.gravity = gravity;
  problem.loadControl = loadControl;
  problem.target = target;
  problem.tolerance = settings_.tolerance;
  problem.stopOnLinearFailure = model_.stiffnessKind() == StiffnessKind::Tangent;
  if (!lastSolutions_.empty()) problem.lastLoadSolution = lastSolutions_.front();
  try {
    if (!loadControl) {
      // The constraint's scale s = 1 / |c . K^-1 f_ref| (N per unit of the control variable).
      if (problem.lastLoadSolution.size() != q_.size()) {
        problem.ensureJacobian(q_);
        std::vector<Eigen::VectorXd> a;
        system_.solve({fRef_}, {0.0}, a);
        problem.lastLoadSolution = a.front();
      }
      const double response = std::fabs(control_(problem.lastLoadSolution));
      if (!(response > 1e-300)) {
        out.failure = "the control variable does not respond to the load (c . K^-1 f_ref = 0)";
        return out;
      }
      problem.constraintScale = 1.0 / response;
    }
  } catch (const std::exception& e) {
    out.failure = std::string("the linear solver failed: ") + e.what();
    return out;
  }

  auto group = Teuchos::rcp(new BorderedGroup(problem, q_, state_.lambda));
  auto balance = Teuchos::rcp(new BalanceStatusTest(settings_.tolerance));
  auto tests = Teuchos::rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
  tests->addStatusTest(balance);
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::FiniteValue));
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::MaxIters(maxIterations)));
  NOX::StatusTest::StatusType status = NOX::StatusTest::Failed;
  Eigen::VectorXd q;
  double lambda = 0;
  try {
    auto solver = NOX::Solver::buildSolver(group, tests, noxParameters(settings_));
    status = solver->solve();
    out.iterations = solver->getNumIterations();
    const auto& solution = dynamic_cast<const BorderedGroup&>(solver->getSolutionGroup());
    q = solution.x().q();
    lambda = solution.x().lambda();
    out.residual = std::max(solution.relativeResidual(), solution.relativeConstraint());
  } catch (const std::exception& e) {
    out.failure = std::string("the nonlinear solver failed: ") + e.what();
  } catch (const char* e) {
    out.failure = std::string("the nonlinear solver failed: ") + e;
  }
  out.linearIterations = problem.linearIterations;
  lastSolutions_.assign(1, problem.lastLoadSolution);
  if (out.failure.empty()) {
    if (status == NOX::StatusTest::Converged && q.allFinite() && std::isfinite(lambda)) {
      out.converged = true;
    } else if (!problem.linearFailure.empty()) {
      out.failure = problem.linearFailure + " in Newton iteration " + std::to_string(out.iterations);
    } else if (!q.allFinite() || !std::isfinite(lambda) || !std::isfinite(out.residual)) {
      out.failure = "the iteration produced a non-finite value";
    } else {
      std::ostringstream m;
      m << "no equilibrium after " << out.iterations << " Newton iterations (out-of-balance " << out.residual << ")";
      out.failure = m.str();
    }
  }
  if (out.converged) problem.ensureTrial(q);  // the line search may have evaluated other points last
  double worst = model_.damageIncrement(local);
  MPI_Allreduce(MPI_IN_PLACE, &worst, 1, MPI_DOUBLE, MPI_MAX, comm_);
  out.maxDamageIncrement = worst;
  if (out.converged && worst > settings_.maxDamageIncrement) {
    std::ostringstream m;
    m << "a contact's damage grew by " << worst << " in one step (limit " << settings_.maxDamageIncrement << ")";
    out.converged = false;
    out.failure = m.str();
  }
  if (!out.converged) {
    model_.revert(local);
    return out;
  }
  // Accept: external work by the trapezoid rule on both loads, energies of the new state.
  const Eigen::VectorXd dq = q - q_;
  state_.externalWork += 0.5 * (state_.lambda + lambda) * fRef_.dot(dq) + 0.5 * (state_.gravity + gravity) * fGrav_.dot(dq);
  model_.commit(local);
  q_ = q;
  state_.lambda = lambda;
  state_.gravity = gravity;
  state_.control = loadControl ? lambda : control_(q);  // under load control the load is the control
  state_.energy = globalEnergies(q);
  return out;
}

StepOutcome PathFollowing::applySelfWeight() { return iterate(0.0, 1.0, true, settings_.maxIterations); }

StepOutcome PathFollowing::advance(double target) {
  const bool loadControl = kind_ == ControlKind::Load;
  if (settings_.stiffness != StiffnessKind::Tangent) return iterate(target, state_.gravity, loadControl, settings_.maxIterations);
  const StepOutcome tangent =
      iterate(target, state_.gravity, loadControl, std::min(settings_.maxIterations, settings_.tangentIterations));
  // Converged, or too large a damage jump (the secant would not help: the increment must shrink).
  if (tangent.converged || tangent.maxDamageIncrement > settings_.maxDamageIncrement) return tangent;
  model_.setStiffnessKind(StiffnessKind::Secant);
  StepOutcome secant = iterate(target, state_.gravity, loadControl, settings_.maxIterations);
  model_.setStiffnessKind(StiffnessKind::Tangent);
  secant.iterations += tangent.iterations;
  secant.linearIterations += tangent.linearIterations;
  secant.secantFallback = secant.converged;
  if (!secant.converged) secant.failure = "tangent: " + tangent.failure + "; secant: " + secant.failure;
  return secant;
}

}  // namespace mesofrac::coupling
