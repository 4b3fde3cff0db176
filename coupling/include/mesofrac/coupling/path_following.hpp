#pragma once
// Quasi-static path following of the damaged beam (EVSB 2015 section 4): self-weight first, then
// steps of a control variable with the load factor lambda as the extra unknown (indirect
// displacement control by a bordered system, doc/model.md 6):
//     f_int(q) = lambda f_ref + g f_g,   c . q = tau.
// Every step is solved by NOX's line-search based Newton method (bordered_group.hpp): the
// Jacobian is the damaged secant or the consistent tangent of the trial state, the line search
// none (full steps) or backtracking on ||F||. With the secant and full steps this is the classical
// secant iteration q = K_s(D)^-1 (lambda f_ref + g f_g). Control variables: the load itself
// (lambda = tau), a displacement (c picks the loading plate) or any linear functional such as the
// CMOD. With the tangent, a step whose Newton iteration fails is retried once with the secant at the
// same increment. A step that does not converge leaves everything as it was (the caller retries
// with a smaller increment). Vectors are system vectors of the LinearSystem's layout.
//
// Energy release control (Gutierrez 2004, Verhoosel et al. 2009) passes snap-backs that no
// displacement-like control can follow: a step prescribes the energy it dissipates,
//     dD = 1/2 [ (lambda0 f_ref + g f_g) . (q - q0) - (lambda - lambda0) f_ref . q0 ],
// the trapezoid-rule work of the loads minus the change of the secant elastic energy
// 1/2 q . (lambda f_ref + g f_g) (exact for a secant damage model in equilibrium, and the same
// split as the run's energy balance). It is linear in (q, lambda), so it is one more bordered
// constraint c . q + c_lambda lambda = tau. At the committed state the secant bordered matrix is
// singular for it (an elastic step dissipates nothing), so the Newton iteration starts from the
// previous step's increment scaled to dissipate dD. It needs the consistent tangent: with the
// secant, each iterate's lambda is about 2 dD / (lambda0 dC), dC the compliance gained by the last
// iterate, and on the tiny beam the iteration jumped to far-away equilibria. A converged step whose
// contacts dissipated more than 10 % more or less than dD is refused: the iteration found an
// equilibrium far from the last one (where the constraint's trapezoid rule no longer measures the
// dissipation).
#include <mpi.h>

#include <Eigen/Core>
#include <string>
#include <utility>
#include <vector>

#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_functional.hpp"
#include "mesofrac/coupling/linear_system.hpp"

namespace mesofrac::coupling {


enum class ControlKind { Load, Functional };
enum class LineSearchKind { None, Backtrack };

// The defaults are those of `mesofrac run` (Solver/...).
struct PathSettings {
  int maxIterations = 80;          // Newton iterations per attempt
  double tolerance = 1e-4;         // |out-of-balance| / |applied| on the free equations
  double maxDamageIncrement = 0.5; // a converged step with a larger local damage change is halved
  StiffnessKind stiffness = StiffnessKind::Secant;
  LineSearchKind lineSearch = LineSearchKind::None;
  // With the tangent: Newton iterations before the step is retried with the secant (same increment).
  int tangentIterations = 20;
  // With the tangent: the first attempt of a step whose out-of-balance after this many Newton
  // iterations is not below the one after the first is given up (then the secant fallback, or a
  // cut-back); 0: never. Only the first attempt (setProgressCheck): a too-large increment is
  // abandoned early, and a step already cut back gets the stall rule and its rescue as without the
  // check (on Hoover Da the check on every attempt cut one step back 8 times and stopped the run).
  int tangentCheckIteration = 0;
  // With the tangent: an attempt whose smallest out-of-balance has not halved in this many Newton
  // iterations is given up (it cycles: a contact flips between loading and unloading); 0: never.
  int tangentStallIterations = 6;
  // With the tangent and full steps: an attempt given up by the stall rule goes on from its best
  // iterate with backtracking on ||F|| (which refuses the steps of the cycle that raise it) for up to
  // Tangent Stall Iterations more, before the secant fallback or a cut-back.
  bool stallRescue = true;
  // With the tangent: an attempt given up by the stall rule (after its rescue, if any) is accepted at
  // its best iterate when that iterate's out-of-balance is below this many times the tolerance
  // (every other check of a step still applies); 1: never, the default. Measured with 10: on Hoover
  // Ca the accepted out-of-balances crept up step after step (1.7e-4, 4.4e-4, 6.7e-4, 1.0e-3: each
  // accepted state is where the next step's cycle starts) until none was below 1e-3; on the tiny
  // beam no more energy release rows reached 30 % post-peak (doc/validation.md).
  double stallAcceptanceFactor = 1;
  // Energy release control: a converged step whose load changes by more than this fraction of the
  // load before it is refused (0: never). Unloading along the secant dissipates nothing, so the
  // constraint of a small dissipation increment also holds far down the secant: the tiny beam with
  // backtracking jumped from 961 N to 215 N in one step (the kept steps of the measured runs: <= 0.14).
  double energyReleaseLoadChange = 0.5;
  // Energy release control: a converged step whose load falls by more than 1 % and by more than
  // this many times its prescribed dissipation relative to the elastic energy, (|dP|/P) / (dD/E),
  // is refused (0: never; coupling/src/secant_jump_test.hpp). Along the secant that ratio is
  // infinite, on a softening branch about 1 (at most 0.93 in the measured runs); Hoover Ce with a D/2
  // band, after 7 cut-backs at 45 % of its peak, unloaded along its secant in 10 % steps at a ratio
  // of 600-750 and "completed" (doc/validation.md).
  double energyReleaseSecantRatio = 20;
  // Inexact Newton (> 0): the Krylov solves of a Newton direction (K b = -F_q, K a = f_ref) stop
  // once the direction's linear residual r_b + dl r_a is below this fraction of what the balance
  // test allows (linearForcing x tolerance x |applied load|), each at most 1e-2 of its right-hand
  // side (BorderedGroup); 0: at the linear solver's own tolerance. 0.1, the default since 2026-12-17:
  // on Hoover Da the same steps, Newton iterations and cut-backs with half the GMRES iterations.
  double linearForcing = 0.1;
  // A step whose out-of-balance ||F|| did not decrease in this many consecutive Newton iterations
  // is given up at once (NOX's stagnation test); 0: only Maximum Iterations ends it.
  int stagnationIterations = 10;
  // With the tangent and the stall rescue: a stalled attempt that backtracking did not rescue (or
  // any, under backtracking) goes on once more from its best iterate with backtracking, each of its
  // Newton directions solved again up to this many times with the softening contacts it unloads
  // (damage growing at the iterate, not at the end of the full step) taken by their secant, the
  // branch the step puts them on; 0: never, the default. Measured on the tiny beam and Hoover De (doc/validation.md).
  int unloadingChecks = 0;
  // Solver/Verbose: NOX prints the out-of-balance and its status tests at every Newton iteration.
  bool verbose = false;
};

struct StepState {
  double lambda = 0;        // load factor (N for a unit reference load)
  double gravity = 0;       // self-weight factor (0 -> 1 in the self-weight step)
  double control = 0;       // the control variable's value
  double externalWork = 0;  // J
  EnergySums energy;        // J
};

struct StepOutcome {
  bool converged = false;
  int iterations = 0;        // Newton iterations of the accepted attempt
  int linearIterations = 0;  // Krylov iterations summed over them
  double residual = 0;       // relative out-of-balance at the end
  double maxDamageIncrement = 0;
  bool damageRefused = false;  // it converged, but maxDamageIncrement exceeded the limit
  std::string failure;       // why it did not converge
  bool secantFallback = false;  // the tangent failed and the secant converged (iterations count both)
  bool stallRescued = false;    // the tangent stalled and converged with backtracking (iterations count both)
  bool unloadingChecked = false;  // ... in the rescue with unloading checks (PathSettings::unloadingChecks)
  bool stallAccepted = false;   // the tangent stalled and its best iterate was accepted (stallAcceptanceFactor)
};

/// The increment of the last accepted step (the energy-release predictor's direction) and the
/// energy it dissipated by the formula of advanceDissipation.
struct StepIncrement {
  Eigen::VectorXd dq;  // empty before the first step after the self-weight
  double dLambda = 0;
  double dissipation = 0;  // J
};

class PathFollowing {
 public:
  PathFollowing(FractureModel& model, LinearSystem& system, Eigen::VectorXd referenceLoad, Eigen::VectorXd gravityLoad,
                ControlKind kind, LinearFunctional control, PathSettings settings, MPI_Comm comm);

  /// Applies the self-weight (lambda = 0, gravity factor 0 -> 1) and commits it.
  StepOutcome applySelfWeight();
  /// One step to control value `target` (load control: lambda = target). On success the state is
  /// committed; on failure everything is as before the call.
  StepOutcome advance(double target);
  /// One step that dissipates `dissipation` J (energy release control, see above); needs a
  /// previous step whose increment dissipates energy at the current state. Commits like advance.
  StepOutcome advanceDissipation(double dissipation);
  const StepIncrement& lastIncrement() const { return lastIncrement_; }

  const Eigen::VectorXd& displacements() const { return q_; }  // committed, system vector
  const StepState& state() const { return state_; }
  ControlKind kind() const { return kind_; }
  const LinearFunctional& control() const { return control_; }
  /// The out-of-balance is measured against the applied load at load factor `lambda` (with the
  /// current self-weight) whenever that is larger than the current one: given the peak so far,
  /// the criterion does not tighten as the load falls after it. 0 (the default): the current load.
  void setReferenceLoad(double lambda) { referenceLoad_ = lambda; }
  /// While set, a converged attempt is not refused for PathSettings::maxDamageIncrement (its
  /// StepOutcome::maxDamageIncrement still says how far the damage grew): for the retry of a step
  /// refused at the minimum increment (Solver/Accept Damage At Minimum Increment).
  void setDamageLimitWaived(bool waived) { damageLimitWaived_ = waived; }
  /// Whether the next attempts apply PathSettings::tangentCheckIteration (the step loop sets it for
  /// a step's first attempt only); on by default.
  void setProgressCheck(bool on) { progressCheck_ = on; }
  /// While above PathSettings::stallAcceptanceFactor, the factor the attempts accept a stall's best
  /// iterate by (the step loop's last resort at the minimum increment); 0: the setting's own.
  void setStallAcceptance(double factor) { stallAcceptance_ = factor; }
  /// Switches the controlling functional between steps (largest-gauge control); the state's
  /// control value becomes the new functional's value.
  void setControl(LinearFunctional control) {
    control_ = std::move(control);
    if (kind_ != ControlKind::Load) state_.control = control_(q_);
  }
  /// The last Newton iteration's K^-1 f_ref (the next solves' initial guess and the scale of the
  /// control constraint), as a list of one vector (empty before the first solve).
  const std::vector<Eigen::VectorXd>& lastSolutions() const { return lastSolutions_; }
  /// Newton directions solved again for the contacts they unload (PathSettings::unloadingChecks),
  /// over every attempt of this object's life.
  long long unloadingResolves() const { return unloadingResolves_; }
  /// Restart: the committed displacements, scalars and last solutions (the model's states are
  /// restored separately), so the run continues as if never stopped.
  void restore(const Eigen::VectorXd& q, const StepState& state, const std::vector<Eigen::VectorXd>& lastSolutions,
               StepIncrement lastIncrement) {
    q_ = q;
    state_ = state;
    lastSolutions_ = lastSolutions;
    lastIncrement_ = std::move(lastIncrement);
    refused_ = {};
  }

 private:
  // What a step prescribes: lambda = target (load control) or c . q + loadCoefficient lambda = target.
  struct Constraint {
    bool loadControl = false;
    const LinearFunctional* functional = nullptr;
    double loadCoefficient = 0;
    double target = 0;
    double dissipation = 0;  // > 0: energy release control of this many J
  };
  // With the tangent: the tangent attempt, then the secant at the same constraint.
  StepOutcome solveStep(const Constraint& constraint, const Eigen::VectorXd& initialQ, double initialLambda);
  // The best iterate of a stalled attempt: where the stall rescue starts.
  struct Iterate {
    Eigen::VectorXd q;
    double lambda = 0;
    double residual = 0;  // its relative out-of-balance
  };
  // One Newton attempt; `stalledAt`, when given, receives the best iterate if the stall rule ended it.
  // `startTolerance` > 0: the start passes as it is when its out-of-balance is below that.
  StepOutcome iterate(const Constraint& constraint, const Eigen::VectorXd& initialQ, double initialLambda, double gravity,
                      int maxIterations, LineSearchKind lineSearch, Iterate* stalledAt = nullptr, double startTolerance = 0);
  EnergySums globalEnergies(const Eigen::VectorXd& q) const;
  // 1/2 q . (lambda f_ref + g f_g) - elastic energy: half the work of the out-of-balance force.
  double outOfBalanceWork(const Eigen::VectorXd& q, double lambda, double gravity, const EnergySums& energy) const;

  FractureModel& model_;
  LinearSystem& system_;
  Eigen::VectorXd fRef_, fGrav_;
  ControlKind kind_;
  LinearFunctional control_;
  PathSettings settings_;
  MPI_Comm comm_;
  Eigen::VectorXd q_;
  StepState state_;
  std::vector<Eigen::VectorXd> lastSolutions_;  // { K^-1 f_ref } of the last Newton iteration
  StepIncrement lastIncrement_;
  // The last converged attempt of this step under the control refused for its damage jump (cleared at
  // a commit): the retry at a smaller increment starts on the straight line to it (refusedStart).
  struct RefusedAttempt {
    Eigen::VectorXd q;
    double lambda = 0;
    double increment = 0;  // of the control
  };
  RefusedAttempt refused_;
  // The start of an attempt with this control increment on the line to the refused attempt (false: none).
  bool refusedStart(double increment, Eigen::VectorXd& q, double& lambda) const;
  double referenceLoad_ = 0;  // setReferenceLoad
  bool damageLimitWaived_ = false;  // setDamageLimitWaived
  bool progressCheck_ = true;       // setProgressCheck
  double stallAcceptance_ = 0;      // setStallAcceptance
  long long unloadingResolves_ = 0;
  bool checkUnloading_ = false;  // the attempt under way is the rescue with unloading checks
};

}  // namespace mesofrac::coupling
