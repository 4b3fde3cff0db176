#pragma once
// The equilibrium of one load step as a NOX group (NOX::Abstract::Group): unknowns x = (q, lambda),
// residual
//     F_q      = f_int(q) - lambda f_ref - g f_g      on the free equations (equation order),
//     F_lambda = s (c . q + c_l lambda - tau)   (indirect control)   or   lambda - tau   (load control),
// with s = 1 / |c . K^-1 f_ref| so that both parts are forces (N) and ||F|| is a meaningful merit
// function for a line search (c_l = 0 except for energy release control). The Newton direction of
// the bordered Jacobian
//     [ K     -f_ref ] [dq]     [F_q     ]
//     [ s c^T  s c_l ] [dl] = - [F_lambda]
// comes from two solves with the same matrix (K a = f_ref, K b = -F_q): dl from the constraint,
// dq = b + dl a. K is the model's secant or consistent tangent at the group's q, whichever the
// FractureModel is set to. The model's trial states and the LinearSystem's matrix are shared by
// all groups of a step (NOX clones groups for the line search); a group re-evaluates them for its
// own q whenever another group has moved them.
#include <NOX_Abstract_Group.H>
#include <mpi.h>

#include <Eigen/Core>
#include <algorithm>
#include <string>
#include <vector>

#include "bordered_vector.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_functional.hpp"
#include "mesofrac/coupling/linear_system.hpp"

namespace mesofrac::coupling {

/// What every group of one step shares: the model, the system, the loads and the step's target.
struct StepProblem {
  StepProblem(FractureModel& m, LinearSystem& s, const Eigen::VectorXd& ref, const Eigen::VectorXd& grav,
              const LinearFunctional& c, MPI_Comm communicator)
      : model(m), system(s), fRef(ref), fGrav(grav), control(c), comm(communicator) {}

  FractureModel& model;
  LinearSystem& system;
  const Eigen::VectorXd& fRef;
  const Eigen::VectorXd& fGrav;
  double gravity = 0;     // self-weight factor of the step
  bool loadControl = false;
  const LinearFunctional& control;
  double target = 0;      // tau
  double loadCoefficient = 0;  // c_l: the constraint is c . q + c_l lambda = tau
  double constraintScale = 1;
  double tolerance = 1e-4;           // of the relative out-of-balance (the balance test's)
  double referenceNorm = 0;          // the out-of-balance is relative to at least this applied-load norm
  // > 0: the Newton direction's solves stop once their residuals are below linearForcing x tolerance
  // of the applied load (PathSettings::linearForcing); 0: at the linear solver's own tolerance.
  double linearForcing = 0;
  MPI_Comm comm;
  Eigen::VectorXd lastLoadSolution;  // K^-1 f_ref of the last Newton solve (initial guess)
  int linearIterations = 0;          // Krylov iterations summed over the step
  std::string linearFailure;         // set when a linear solve failed or did not converge
  // The tangent: a linear solve that does not converge ends the attempt at once (the secant
  // fallback takes over) instead of going on with inexact directions.
  bool stopOnLinearFailure = false;
  // The tangent: up to this many times a Newton direction is recomputed with the contacts it
  // unloads (damage growing at q, not at q + dq) taken by their secant (PathSettings::unloadingChecks).
  int unloadingChecks = 0;
  int unloadingResolves = 0;         // such recomputations summed over the step

  /// The model's trial states for displacements q (re-evaluated only when q changed).
  void ensureTrial(const Eigen::VectorXd& q);
  /// The system's matrix assembled at q (re-assembled only when q changed).
  void ensureJacobian(const Eigen::VectorXd& q);
  /// The next ensureJacobian assembles again (the model's unloading contacts changed).
  void invalidateJacobian() { jacobianValid_ = false; }

 private:
  Eigen::VectorXd trialOf_, jacobianOf_;
  bool trialValid_ = false, jacobianValid_ = false;
};

class BorderedGroup : public NOX::Abstract::Group {
 public:
  BorderedGroup(StepProblem& problem, const Eigen::VectorXd& q, double lambda);

  NOX::Abstract::Group& operator=(const NOX::Abstract::Group& source) override;
  void setX(const NOX::Abstract::Vector& y) override;
  void computeX(const NOX::Abstract::Group& grp, const NOX::Abstract::Vector& d, double step) override;
  ReturnType computeF() override;
  ReturnType computeJacobian() override;
  ReturnType computeNewton(Teuchos::ParameterList& params) override;

  bool isF() const override { return isF_; }
  bool isJacobian() const override { return isJacobian_; }
  bool isNewton() const override { return isNewton_; }
  const NOX::Abstract::Vector& getX() const override { return *x_; }
  const NOX::Abstract::Vector& getF() const override { return *f_; }
  double getNormF() const override { return f_->norm(); }
  const NOX::Abstract::Vector& getGradient() const override { return *gradient_; }
  const NOX::Abstract::Vector& getNewton() const override { return *newton_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getXPtr() const override { return x_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getFPtr() const override { return f_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getGradientPtr() const override { return gradient_; }
  Teuchos::RCP<const NOX::Abstract::Vector> getNewtonPtr() const override { return newton_; }
  Teuchos::RCP<NOX::Abstract::Group> clone(NOX::CopyType type = NOX::DeepCopy) const override;

  const BorderedVector& x() const { return *x_; }
  /// The larger of |F_q| and |F_lambda|, each relative to the applied load |lambda f_ref + g f_g|
  /// (after computeF): what the convergence, progress and stagnation checks compare.
  double relativeOutOfBalance() const { return std::max(relativeResidual_, relativeConstraint_); }

 private:
  void copyFrom(const BorderedGroup& source);
  // The load increment dl of the direction b + dl a that satisfies the constraint; false (with
  // problem.linearFailure set, dl NaN) when the constraint does not respond to the load.
  bool loadIncrement(const Eigen::VectorXd& a, const Eigen::VectorXd& b, double& dl) const;
  // PathSettings::linearForcing > 0: b and a solved only as accurately as the direction needs
  // (b initial guess in b; a from the last load solution); dl as loadIncrement gives it.
  LinearSolveReport solveInexactly(Eigen::VectorXd& a, Eigen::VectorXd& b, double& dl) const;
  // The direction's two solves at the group's q with the system's current matrix (a, b in: initial
  // guesses; out: K^-1 f_ref, -K^-1 F_q); false when dl could not be had (problem.linearFailure says why).
  bool solveDirection(Eigen::VectorXd& a, Eigen::VectorXd& b, double& dl, LinearSolveReport& report) const;
  // Flags of the contacts whose damage grows at q but not at q + dq (empty when none on any rank).
  std::vector<char> unloadedBy(const Eigen::VectorXd& dq) const;
  void resetFlags() { isF_ = isJacobian_ = isNewton_ = false; }

  StepProblem& problem_;
  Teuchos::RCP<BorderedVector> x_, f_, newton_, gradient_;
  Eigen::VectorXd systemResidual_;  // F_q as system forces (what the solves take)
  double relativeResidual_ = 0, relativeConstraint_ = 0;
  double appliedNorm_ = 0;  // what relativeResidual_ is relative to
  bool isF_ = false, isJacobian_ = false, isNewton_ = false;
};

}  // namespace mesofrac::coupling
