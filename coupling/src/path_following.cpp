#include "mesofrac/coupling/path_following.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mesofrac::coupling {

PathFollowing::PathFollowing(FractureModel& model, LinearSystem& system, Eigen::VectorXd referenceLoad,
                             Eigen::VectorXd gravityLoad, ControlKind kind, LinearFunctional control, PathSettings settings,
                             MPI_Comm comm)
    : model_(model), system_(system), fRef_(std::move(referenceLoad)), fGrav_(std::move(gravityLoad)), kind_(kind),
      control_(std::move(control)), settings_(settings), comm_(comm), q_(Eigen::VectorXd::Zero(system.layout().equationCount())) {}

Eigen::VectorXd PathFollowing::globalInternalForces(const Eigen::VectorXd& q) const {
  // Each element on exactly one rank, then summed over ranks (system vector, masters padded).
  Eigen::VectorXd f = system_.layout().pad(model_.internalForces(q, system_.countedElements()));
  MPI_Allreduce(MPI_IN_PLACE, f.data(), static_cast<int>(f.size()), MPI_DOUBLE, MPI_SUM, comm_);
  return f;
}

EnergySums PathFollowing::globalEnergies(const Eigen::VectorXd& q) const {
  const EnergySums local = model_.energies(q, system_.countedElements());
  double v[2] = {local.elastic, local.dissipated};
  MPI_Allreduce(MPI_IN_PLACE, v, 2, MPI_DOUBLE, MPI_SUM, comm_);
  return {v[0], v[1]};
}

StepOutcome PathFollowing::iterate(double target, double gravity, bool loadControl) {
  const auto& local = system_.localElements();
  const DofLayout& layout = system_.layout();
  model_.revert(local);
  StepOutcome out;
  Eigen::VectorXd q = q_;
  double lambda = state_.lambda;
  const double tiny = 1e-300;
  for (int k = 1; k <= settings_.maxIterations; ++k) {
    std::vector<Eigen::VectorXd>& solutions = guesses_;  // the last solutions as initial guesses
    LinearSolveReport report;
    try {
      system_.assemble(model_);
      report = system_.solve({fRef_, gravity * fGrav_}, {0.0, gravity}, solutions);
    } catch (const std::exception& e) {
      out.failure = std::string("the linear solver failed: ") + e.what();
      solutions.clear();
      break;
    }
    out.linearIterations += report.iterations;
    if (!report.converged) {
      out.failure = "the linear solver did not converge in secant iteration " + std::to_string(k);
      break;
    }
    if (loadControl) {
      lambda = target;
    } else {
      const double stiffness = control_(solutions[0]);
      if (!(std::fabs(stiffness) > tiny)) {
        out.failure = "the control variable does not respond to the load (c . K^-1 f_ref = 0)";
        break;
      }
      lambda = (target - control_(solutions[1])) / stiffness;
    }
    q = lambda * solutions[0] + solutions[1];
    model_.updateTrial(q, local);
    const Eigen::VectorXd r = globalInternalForces(q) - lambda * fRef_ - gravity * fGrav_;
    const double applied = layout.freeNorm(lambda * fRef_ + gravity * fGrav_);
    out.residual = layout.freeNorm(r) / std::max(applied, tiny);
    out.iterations = k;
    if (!std::isfinite(out.residual) || !std::isfinite(lambda)) {
      out.failure = "the iteration produced a non-finite value";
      break;
    }
    if (out.residual <= settings_.tolerance) {
      out.converged = true;
      break;
    }
  }
  if (!out.converged && out.failure.empty()) {
    std::ostringstream m;
    m << "no equilibrium after " << settings_.maxIterations << " secant iterations (out-of-balance " << out.residual << ")";
    out.failure = m.str();
  }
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
  state_.control = control_(q);
  state_.energy = globalEnergies(q);
  return out;
}

StepOutcome PathFollowing::applySelfWeight() { return iterate(0.0, 1.0, true); }

StepOutcome PathFollowing::advance(double target) { return iterate(target, state_.gravity, kind_ == ControlKind::Load); }

}  // namespace mesofrac::coupling
