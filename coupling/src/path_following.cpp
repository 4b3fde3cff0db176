#include "mesofrac/coupling/path_following.hpp"

#include <NOX_Solver_Factory.H>
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Combo.H>
#include <NOX_StatusTest_FiniteValue.H>
#include <NOX_StatusTest_MaxIters.H>
#include <NOX_StatusTest_Stagnation.H>
#include <NOX_Utils.H>
#include <Teuchos_ParameterList.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "balance_status_test.hpp"
#include "bordered_group.hpp"
#include "progress_status_test.hpp"
#include "secant_jump_test.hpp"
#include "stall_status_test.hpp"

namespace mesofrac::coupling {

namespace {

Teuchos::RCP<Teuchos::ParameterList> noxParameters(LineSearchKind lineSearch, bool verbose) {
  auto p = Teuchos::rcp(new Teuchos::ParameterList("NOX"));
  p->set("Nonlinear Solver", "Line Search Based");
  // Verbose: NOX prints ||F|| and the status tests at every Newton iteration.
  p->sublist("Printing").set("Output Information", verbose
                                                       ? NOX::Utils::Error + NOX::Utils::OuterIteration + NOX::Utils::OuterIterationStatusTest
                                                       : NOX::Utils::Error);
  p->sublist("Direction").set("Method", "Newton");
  // An inexactly solved Newton system still gives a usable direction; the balance test decides.
  p->sublist("Direction").sublist("Newton").set("Rescue Bad Newton Solve", true);
  Teuchos::ParameterList& search = p->sublist("Line Search");
  if (lineSearch == LineSearchKind::Backtrack) {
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
  // Every element's energies from the one rank that counts it (the reduction adds exact zeros to
  // them), then added in element order: the same sums bit for bit on any number of ranks.
  std::vector<double> each(2 * model_.elementCount(), 0.0);
  for (std::size_t e : system_.countedElements()) {
    const EnergySums one = model_.elementEnergies(q, e);
    each[2 * e] = one.elastic;
    each[2 * e + 1] = one.dissipated;
  }
  MPI_Allreduce(MPI_IN_PLACE, each.data(), static_cast<int>(each.size()), MPI_DOUBLE, MPI_SUM, comm_);
  EnergySums sums;
  for (std::size_t e = 0; e < model_.elementCount(); ++e) {
    sums.elastic += each[2 * e];
    sums.dissipated += each[2 * e + 1];
  }
  return sums;
}

StepOutcome PathFollowing::iterate(const Constraint& constraint, const Eigen::VectorXd& initialQ, double initialLambda,
                                   double gravity, int maxIterations, LineSearchKind lineSearch, Iterate* stalledAt,
                                   double startTolerance) {
  const auto& local = system_.localElements();
  model_.revert(local);
  StepOutcome out;
  const LinearFunctional none;
  StepProblem problem(model_, system_, fRef_, fGrav_, constraint.functional ? *constraint.functional : none, comm_);
  problem.gravity = gravity;
  problem.loadControl = constraint.loadControl;
  problem.loadCoefficient = constraint.loadCoefficient;
  problem.target = constraint.target;
  problem.tolerance = settings_.tolerance;
  problem.linearForcing = settings_.linearForcing;
  problem.unloadingChecks = checkUnloading_ ? settings_.unloadingChecks : 0;
  if (referenceLoad_ > 0) problem.referenceNorm = system_.layout().freeNorm(referenceLoad_ * fRef_ + gravity * fGrav_);
  problem.stopOnLinearFailure = model_.stiffnessKind() == StiffnessKind::Tangent;
  if (!lastSolutions_.empty()) problem.lastLoadSolution = lastSolutions_.front();
  try {
    if (!constraint.loadControl) {
      // The constraint's scale s = 1 / |c . K^-1 f_ref| (N per unit of the control variable).
      if (problem.lastLoadSolution.size() != q_.size()) {
        problem.ensureJacobian(q_);
        std::vector<Eigen::VectorXd> a;
        system_.solve({fRef_}, {0.0}, a);
        problem.lastLoadSolution = a.front();
      }
      const double response = std::fabs(problem.control(problem.lastLoadSolution));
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

  auto group = Teuchos::rcp(new BorderedGroup(problem, initialQ, initialLambda));
  // The energy release predictor (the last increment, scaled) satisfies its linear constraint
  // exactly; when it is also in equilibrium it is the step's solution. Ce's step 80 needed this:
  // every Newton iteration from its predictor (out-of-balance 9.8e-5 after the 3rd halving)
  // entered a period-2 cycle above the tolerance. The dissipation check below still applies.
  const bool predictorMayPass = constraint.dissipation > 0 && initialQ.size() == q_.size() && initialQ != q_;
  auto balance = startTolerance > 0 ? Teuchos::rcp(new BalanceStatusTest(startTolerance, true))
                                    : Teuchos::rcp(new BalanceStatusTest(settings_.tolerance, predictorMayPass));
  auto tests = Teuchos::rcp(new NOX::StatusTest::Combo(NOX::StatusTest::Combo::OR));
  tests->addStatusTest(balance);
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::FiniteValue));
  tests->addStatusTest(Teuchos::rcp(new NOX::StatusTest::MaxIters(maxIterations)));
  Teuchos::RCP<NOX::StatusTest::Stagnation> stagnation;
  if (settings_.stagnationIterations > 0) {
    stagnation = Teuchos::rcp(new NOX::StatusTest::Stagnation(settings_.stagnationIterations, 1.0));
    tests->addStatusTest(stagnation);
  }
  // The tangent's own tests: not for the secant fallback, which converges slowly but surely.
  const bool tangentAttempt = settings_.stiffness == StiffnessKind::Tangent && model_.stiffnessKind() == StiffnessKind::Tangent;
  Teuchos::RCP<ProgressStatusTest> progress;
  if (tangentAttempt && progressCheck_ && settings_.tangentCheckIteration > 0) {
    progress = Teuchos::rcp(new ProgressStatusTest(settings_.tangentCheckIteration));
    tests->addStatusTest(progress);
  }
  Teuchos::RCP<StallStatusTest> stall;
  if (tangentAttempt && settings_.tangentStallIterations > 0) {
    stall = Teuchos::rcp(new StallStatusTest(settings_.tangentStallIterations, stalledAt != nullptr));
    tests->addStatusTest(stall);
  }
  NOX::StatusTest::StatusType status = NOX::StatusTest::Failed;
  Eigen::VectorXd q;
  double lambda = 0;
  try {
    auto solver = NOX::Solver::buildSolver(group, tests, noxParameters(lineSearch, settings_.verbose));
    status = solver->solve();
    out.iterations = solver->getNumIterations();
    const auto& solution = dynamic_cast<const BorderedGroup&>(solver->getSolutionGroup());
    q = solution.x().q();
    lambda = solution.x().lambda();
    out.residual = solution.relativeOutOfBalance();
  } catch (const std::exception& e) {
    out.failure = std::string("the nonlinear solver failed: ") + e.what();
  } catch (const char* e) {
    out.failure = std::string("the nonlinear solver failed: ") + e;
  }
  out.linearIterations = problem.linearIterations;
  unloadingResolves_ += problem.unloadingResolves;
  lastSolutions_.assign(1, problem.lastLoadSolution);
  if (out.failure.empty()) {
    if (status == NOX::StatusTest::Converged && q.allFinite() && std::isfinite(lambda)) {
      out.converged = true;
    } else if (progress && progress->getStatus() == NOX::StatusTest::Failed) {
      std::ostringstream m;
      m << "the out-of-balance after " << progress->checkIteration() << " Newton iterations (" << progress->atCheck()
        << ") is not below the one after the first (" << progress->first() << ")";
      out.failure = m.str();
    } else if (stall && stall->getStatus() == NOX::StatusTest::Failed) {
      std::ostringstream m;
      m << "the smallest out-of-balance (" << stall->detector().best() << " after " << out.iterations
        << " Newton iterations) did not halve in the last " << stall->detector().window() << " (from "
        << stall->detector().bestBeforeWindow() << ")";
      out.failure = m.str();
      if (stalledAt && stall->bestQ().size() == q_.size())
        *stalledAt = Iterate{stall->bestQ(), stall->bestLambda(), stall->detector().best()};
    } else if (!problem.linearFailure.empty()) {
      out.failure = problem.linearFailure + " in Newton iteration " + std::to_string(out.iterations);
    } else if (!q.allFinite() || !std::isfinite(lambda) || !std::isfinite(out.residual)) {
      out.failure = "the iteration produced a non-finite value";
    } else if (stagnation && stagnation->getStatus() == NOX::StatusTest::Failed) {
      std::ostringstream m;
      m << "the out-of-balance did not decrease in " << settings_.stagnationIterations << " consecutive Newton iterations (at "
        << out.iterations << ", out-of-balance " << out.residual << ")";
      out.failure = m.str();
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
  if (out.converged && worst > settings_.maxDamageIncrement && !damageLimitWaived_) {
    std::ostringstream m;
    m << "a contact's damage grew by " << worst << " in one step (limit " << settings_.maxDamageIncrement << ")";
    out.converged = false;
    out.damageRefused = true;
    out.failure = m.str();
    if (!constraint.loadControl && !(constraint.dissipation > 0)) {
      refused_.q = q;
      refused_.lambda = lambda;
      refused_.increment = constraint.target - state_.control;
    }
  }
  EnergySums energy;
  if (out.converged) energy = globalEnergies(q);
  if (out.converged && constraint.dissipation > 0) {
    // The constraint measures the dissipation by the loads (1/2 q . F), the contacts by their own
    // forces (1/2 q . f_int): the two differ by the out-of-balance work 1/2 q . (F - f_int) at each
    // end of the step, up to ~tolerance x elastic energy, which near a limit point is larger than
    // the increments themselves; what is left is the path-integration error of a step too large.
    const double released = energy.dissipated - state_.energy.dissipated;
    const double expected = constraint.dissipation + outOfBalanceWork(q, lambda, gravity, energy) -
                            outOfBalanceWork(q_, state_.lambda, state_.gravity, state_.energy);
    // The contacts' dissipation must lie between the two estimates (give or take 10 % of the
    // prescribed increment): when the out-of-balance work changes by more than the increment
    // itself, the step is below what the tolerance resolves, not far away (the tiny beam at 58 % of
    // its peak: the contacts dissipated 6.7e-5 J, the loads 2.7e-7 J, 7.7e-5 J with the correction).
    const double slack = 0.1 * constraint.dissipation;
    if (released > std::max(expected, constraint.dissipation) + slack ||
        released < std::min(expected, constraint.dissipation) - slack) {
      std::ostringstream m;
      m << "the contacts dissipated " << released << " J instead of the prescribed " << constraint.dissipation << " J ("
        << expected << " J with the out-of-balance work; an equilibrium far from the last one)";
      out.converged = false;
      out.failure = m.str();
    }
  }
  if (out.converged && constraint.dissipation > 0 && settings_.energyReleaseLoadChange > 0 &&
      std::fabs(lambda - state_.lambda) > settings_.energyReleaseLoadChange * std::fabs(state_.lambda)) {
    std::ostringstream m;
    m << "the load changed from " << state_.lambda << " to " << lambda << " in one energy release step (limit "
      << settings_.energyReleaseLoadChange << " of it; an equilibrium far from the last one, down the secant)";
    out.converged = false;
    out.failure = m.str();
  }
  // (isSecantJump is false without a prescribed dissipation, i.e. outside energy release control.)
  if (out.converged &&
      isSecantJump(state_.lambda, lambda, constraint.dissipation, state_.energy.elastic, settings_.energyReleaseSecantRatio)) {
    std::ostringstream m;
    m << "the load fell from " << state_.lambda << " to " << lambda << " for a dissipation of " << constraint.dissipation
      << " J, " << secantRatio(state_.lambda, lambda, constraint.dissipation, state_.energy.elastic)
      << " times its share of the elastic energy (limit " << settings_.energyReleaseSecantRatio
      << "; an unloading along the secant, not the softening branch)";
    out.converged = false;
    out.failure = m.str();
  }
  if (!out.converged) {
    model_.revert(local);
    return out;
  }
  // Accept: external work by the trapezoid rule on both loads, energies of the new state.
  Eigen::VectorXd dq = q - q_;
  const double work = 0.5 * (state_.lambda + lambda) * fRef_.dot(dq) + 0.5 * (state_.gravity + gravity) * fGrav_.dot(dq);
  // The secant elastic energy 1/2 q . (lambda f_ref + g f_g) at both ends: what the step dissipated.
  const double elasticChange = 0.5 * (q.dot(lambda * fRef_ + gravity * fGrav_) - q_.dot(state_.lambda * fRef_ + state_.gravity * fGrav_));
  lastIncrement_.dissipation = work - elasticChange;
  lastIncrement_.dLambda = lambda - state_.lambda;
  lastIncrement_.dq = std::move(dq);
  state_.externalWork += work;
  model_.commit(local);
  q_ = q;
  state_.lambda = lambda;
  state_.gravity = gravity;
  state_.control = constraint.loadControl ? lambda : control_(q);  // under load control the load is the control
  state_.energy = energy;
  refused_ = RefusedAttempt{};
  return out;
}

bool PathFollowing::refusedStart(double increment, Eigen::VectorXd& q, double& lambda) const {
  // The control's constraint is linear in q and vanishes with the increment at the committed state:
  // the point at the fraction r of the way to the refused equilibrium satisfies the retry's exactly,
  // and its damage is about what the smaller increment will cause (the committed state's tangent
  // predictor knows only the slopes of the contacts then softening). Not under energy release
  // control: there the refused equilibrium may lie on another branch, and retries started towards
  // it kept landing down the secant (the energy-release regression beam stopped at step 26).
  if (refused_.q.size() != q_.size() || !(std::fabs(refused_.increment) > 0)) return false;
  const double r = increment / refused_.increment;
  if (!(r > 0 && r < 1)) return false;
  q = q_ + r * (refused_.q - q_);
  lambda = state_.lambda + r * (refused_.lambda - state_.lambda);
  return true;
}

double PathFollowing::outOfBalanceWork(const Eigen::VectorXd& q, double lambda, double gravity, const EnergySums& energy) const {
  return 0.5 * q.dot(lambda * fRef_ + gravity * fGrav_) - energy.elastic;
}

StepOutcome PathFollowing::applySelfWeight() {
  Constraint weight;
  weight.loadControl = true;
  weight.target = 0.0;
  return iterate(weight, q_, state_.lambda, 1.0, settings_.maxIterations, settings_.lineSearch);
}

StepOutcome PathFollowing::advance(double target) {
  Constraint c;
  c.loadControl = kind_ == ControlKind::Load;
  c.functional = &control_;
  c.target = target;
  Eigen::VectorXd q;
  double lambda = 0;
  if (!c.loadControl && refusedStart(target - state_.control, q, lambda)) return solveStep(c, q, lambda);
  return solveStep(c, q_, state_.lambda);
}

StepOutcome PathFollowing::advanceDissipation(double dissipation) {
  StepOutcome out;
  // c = 1/2 (lambda0 f_ref + g f_g), c_lambda = -1/2 f_ref . q0, tau = dD + c . q0 + c_lambda lambda0.
  const Eigen::VectorXd half = 0.5 * (state_.lambda * fRef_ + state_.gravity * fGrav_);
  LinearFunctional released;
  for (Eigen::Index i = 0; i < half.size(); ++i)
    if (half[i] != 0.0) released.terms.emplace_back(i, half[i]);
  Constraint c;
  c.functional = &released;
  c.loadCoefficient = -0.5 * fRef_.dot(q_);
  c.target = dissipation + released(q_) + c.loadCoefficient * state_.lambda;
  c.dissipation = dissipation;
  // Predictor: the last increment, scaled to dissipate dD by the same (linear) measure.
  const StepIncrement& last = lastIncrement_;
  // (Before any dissipation the secant is the undamaged one and the constraint singular.)
  const double rate = last.dq.size() == q_.size() ? released(last.dq) + c.loadCoefficient * last.dLambda : 0.0;
  if (!(state_.energy.dissipated > 0.0) || !(rate > 1e-9 * std::fabs(released(last.dq)))) {
    out.failure = "energy release control needs a previous step that dissipates energy in its direction";
    return out;
  }
  const double scale = dissipation / rate;
  return solveStep(c, q_ + scale * last.dq, state_.lambda + scale * last.dLambda);
}

StepOutcome PathFollowing::solveStep(const Constraint& constraint, const Eigen::VectorXd& initialQ, double initialLambda) {
  if (settings_.stiffness != StiffnessKind::Tangent)
    return iterate(constraint, initialQ, initialLambda, state_.gravity, settings_.maxIterations, settings_.lineSearch);
  Iterate stalledAt;
  // The rescues of a stalled attempt, each from the best iterate so far. A cycling tangent often
  // sits just above the tolerance (Hoover De at step 39: 1.09e-4, 1.34e-4, 1.0e-3, 1.09e-4, ...
  // against 1e-4). Backtracking from the best iterate breaks some such cycles without a cut-back
  // (Da 1 of 1, De 1 of 3), not all (Ce's at step 79: doc/validation.md); a run with backtracking has done it
  // already. With Unloading Checks the directions are then also solved again with the softening
  // contacts they unload taken by their secant: the cycle's full steps unload some and land far
  // off (the tiny beam's barrier). Not first: far from equilibrium (the unit test's 20x step) that
  // diverged where backtracking alone converged.
  struct Rescue {
    bool checkUnloading;
    const char* how;
  };
  std::vector<Rescue> rescues;
  if (settings_.stallRescue && settings_.lineSearch == LineSearchKind::None) rescues.push_back({false, "with backtracking"});
  if (settings_.stallRescue && settings_.unloadingChecks > 0) rescues.push_back({true, "with backtracking and unloading checks"});
  const double acceptFactor = std::max(settings_.stallAcceptanceFactor, stallAcceptance_);
  const bool mayAcceptStall = acceptFactor > 1;
  StepOutcome tangent = iterate(constraint, initialQ, initialLambda, state_.gravity,
                                std::min(settings_.maxIterations, settings_.tangentIterations), settings_.lineSearch,
                                !rescues.empty() || mayAcceptStall ? &stalledAt : nullptr);
  if (!tangent.converged && stalledAt.q.size() > 0) {
    Iterate best = stalledAt;
    for (const Rescue& how : rescues) {
      Iterate rescueBest;
      checkUnloading_ = how.checkUnloading;
      StepOutcome rescued = iterate(constraint, best.q, best.lambda, state_.gravity,
                                    std::min(settings_.maxIterations, settings_.tangentIterations), LineSearchKind::Backtrack,
                                    &rescueBest);
      checkUnloading_ = false;
      rescued.iterations += tangent.iterations;
      rescued.linearIterations += tangent.linearIterations;
      if (rescued.converged || rescued.damageRefused) {
        rescued.stallRescued = rescued.converged;
        rescued.unloadingChecked = rescued.converged && how.checkUnloading;
        return rescued;
      }
      tangent.iterations = rescued.iterations;
      tangent.linearIterations = rescued.linearIterations;
      tangent.failure += std::string("; from its best iterate ") + how.how + ": " + rescued.failure;
      if (rescueBest.q.size() > 0 && rescueBest.residual < best.residual) best = rescueBest;
    }
    // Opt-in (Stall Acceptance Factor > 1): the best iterate within the factor of the tolerance is
    // the step's solution, every check of a converged step still applied to it. Off by default:
    // measured with 10, each accepted state is where the next step's cycle starts, so the accepted
    // out-of-balances crept up (Ca: 1.7e-4 to 1.0e-3 in five steps; doc/validation.md).
    if (mayAcceptStall && best.residual <= acceptFactor * settings_.tolerance) {
      StepOutcome accepted = iterate(constraint, best.q, best.lambda, state_.gravity, 1, LineSearchKind::None, nullptr,
                                     acceptFactor * settings_.tolerance);
      accepted.iterations += tangent.iterations;
      accepted.linearIterations += tangent.linearIterations;
      if (accepted.converged || accepted.damageRefused) {
        accepted.stallAccepted = accepted.converged;
        return accepted;
      }
      std::ostringstream m;
      m << "; its best iterate (out-of-balance " << best.residual << ") was not accepted: " << accepted.failure;
      tangent.failure += m.str();
    }
  }
  // Converged, or too large a damage jump (the secant would not help: the increment must shrink),
  // or energy release control (its secant iteration is unstable: lambda follows 2 dD / dC of the
  // compliance change of the last iterate, which it wildly over- and undershoots).
  if (tangent.converged || tangent.maxDamageIncrement > settings_.maxDamageIncrement || constraint.dissipation > 0) return tangent;
  model_.setStiffnessKind(StiffnessKind::Secant);
  StepOutcome secant = iterate(constraint, initialQ, initialLambda, state_.gravity, settings_.maxIterations, settings_.lineSearch);
  model_.setStiffnessKind(StiffnessKind::Tangent);
  secant.iterations += tangent.iterations;
  secant.linearIterations += tangent.linearIterations;
  secant.secantFallback = secant.converged;
  if (!secant.converged) secant.failure = "tangent: " + tangent.failure + "; secant: " + secant.failure;
  return secant;
}

}  // namespace mesofrac::coupling
