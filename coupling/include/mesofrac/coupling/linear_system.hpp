#pragma once
// The distributed linear system of a model over MPI: a Tpetra graph built once from the
// elements' connectivity and the DofLayout (slabs along x), matrix values refilled from the
// model's current element stiffnesses (elastic or damaged secant) as often as needed, and solves
// for one or several right-hand sides with a solver from a Stratimikos parameter list (Belos CG or
// GMRES with MueLu or Ifpack2, or Amesos2 KLU2 or Tacho). Prescribed and slave DOFs are eliminated
// symmetrically (identity rows); rotations are scaled by the model's rotation length so
// translations and rotations have one magnitude. Vectors in and out are system vectors of the
// layout (every rank passes and gets the whole vector). Light header: Trilinos stays in the .cpp.
#include <mpi.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "mesofrac/coupling/dof_layout.hpp"
#include "mesofrac/coupling/linear_functional.hpp"
#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

// DirectCholesky: Tacho's supernodal Cholesky on rank 0, for symmetric positive-definite matrices
// (the secant stiffness). CgCholesky: CG on the assembled (SPD) matrix preconditioned by Cholesky
// factors of the same or an earlier assembly (reuseFactors). GmresCholesky: GMRES on the
// assembled (non-symmetric tangent) matrix, right-preconditioned by the Cholesky factors of the
// matrix given to assemblePreconditioner (the secant), or of the operator itself when none was given.
enum class LinearSolverChoice { DirectKlu2, CgMueLu, CgIfpack2, GmresMueLu, DirectCholesky, GmresCholesky, CgCholesky };

struct LinearSolverSettings {
  // The defaults are those of `mesofrac run` (Solver/...): the input schema takes them from here.
  // CG+Cholesky: the secant path of Cholesky (to round-off) with far fewer factorizations
  // (doc/performance.md, "Linear solver of secant runs"); checkpoints keep its factors' values.
  LinearSolverChoice choice = LinearSolverChoice::CgCholesky;
  double tolerance = 1e-7;  // relative residual of the Krylov solvers
  int maxIterations = 1000;
  // CgCholesky, GmresCholesky: when the Cholesky factors of an earlier assembly give way to new
  // ones. A solve that fails with old factors is redone with fresh ones in either case.
  //  IterationLimit: the factors are kept as long as the last solve needed at most reuseFactors
  //    Krylov iterations per right-hand side (0: new factors at every assembly).
  //  Cost: they are renewed when the last solve's iterations per right-hand side exceed the
  //    average cost per right-hand side since the last factorization, the factorization counted
  //    as factorizationCost iterations (the renewal rule that minimizes the average cost when old
  //    factors get steadily worse). Counts, not timings: the same run takes the same decisions.
  int reuseFactors = 10;
  enum class FactorReuse { IterationLimit, Cost };
  FactorReuse factorReuse = FactorReuse::Cost;
  // Cost: a factorization's cost in preconditioned Krylov iterations of one right-hand side;
  // 0: estimated from the factor's structure (factorizationCostEstimate).
  double factorizationCost = 0;
  // CgCholesky, GmresCholesky: the precision of the preconditioner's Cholesky factors. Single
  // halves their memory and the memory traffic of the triangular solves that dominate a Krylov
  // iteration; the Krylov iteration itself stays in double, so the solution's accuracy is the
  // tolerance's either way (Cholesky, the direct solver, always factorizes in double).
  enum class FactorPrecision { Double, Single };
  FactorPrecision factorPrecision = FactorPrecision::Single;
  // CgCholesky, GmresCholesky: the bordered Newton direction of path following (dq, dl) in one
  // GMRES solve of the bordered matrix (not symmetric: GMRES with CG+Cholesky too), preconditioned
  // by the bordering of the factors (Augmented), or in two solves with K (TwoSolves: K a = f_ref,
  // K b = -F_q, dl from the constraint).
  enum class BorderedSolve { Augmented, TwoSolves };
  BorderedSolve borderedSolve = BorderedSolve::Augmented;
  // Solver/Verbose: MueLu's set-up report and Tacho's factorization report.
  bool verbose = false;
};

// A factorization's cost in Krylov iterations of one right-hand side preconditioned by its
// factors: flops of the factorization over those of an iteration (two triangular solves, a
// product with the matrix and the Krylov vector updates), divided by how much faster per flop the
// dense blocks of the supernodal factorization run than the triangular solves (measured here:
// see the .cpp).
double factorizationCostEstimate(double factorFlops, long long factorEntries, long long matrixEntries, long long rows);

struct LinearSolveReport {
  int iterations = 0;  // Krylov iterations (0 for the direct solver)
  int factorizations = 0;  // numeric Cholesky (or KLU2) factorizations done for this solve
  bool converged = false;
  double seconds = 0;  // preconditioner or factorization set-up included
};

class LinearSystem {
 public:
  /// Builds the graph. The layout must come from the same model and the communicator's size.
  LinearSystem(const StiffnessModel& model, const DofLayout& layout, LinearSolverSettings settings, MPI_Comm comm);
  ~LinearSystem();
  LinearSystem(const LinearSystem&) = delete;
  LinearSystem& operator=(const LinearSystem&) = delete;

  /// Refills the matrix from model.elementStiffness (same connectivity as at construction). The
  /// elements the model reports constant (elementIsConstant) are summed at the first assembly of
  /// that model object and their sum reused afterwards.
  void assemble(const StiffnessModel& model);
  /// GmresCholesky only (otherwise nothing): the matrix whose factors precondition the next solves,
  /// from the model's current element stiffnesses; call it before assemble().
  void assemblePreconditioner(const StiffnessModel& model);
  /// Whether assemblePreconditioner does anything (GmresCholesky).
  bool takesPreconditioner() const;
  /// Solves K q_c = f_c with the prescribed DOFs at factors[c] times their values, for every
  /// column c. loads: system vectors of forces (slave entries are added to their master).
  /// When `solutions` holds one vector per load on entry, they are the Krylov solvers' initial
  /// guesses (the tolerance is relative to the right-hand side). `columnTolerances`, when not
  /// empty (one per load), loosens the Krylov solvers' relative tolerance per column: column c
  /// stops at max(settings' tolerance, columnTolerances[c]) (the direct solvers ignore it).
  LinearSolveReport solve(const std::vector<Eigen::VectorXd>& loads, const std::vector<double>& prescribedFactors,
                          std::vector<Eigen::VectorXd>& solutions, const std::vector<double>& columnTolerances = {});

  /// Whether solveBordered is what this system does for the bordered direction (CgCholesky or
  /// GmresCholesky with BorderedSolve::Augmented).
  bool solvesBordered() const;
  /// The bordered Newton direction in one GMRES solve (solvesBordered(); see bordered_krylov.hpp):
  ///     [ K      -f    ] [dq]   [ r     ]
  ///     [ s c^T  s c_l ] [dl] = [ s rho ]
  /// f and r are loads (system vectors; the prescribed DOFs of dq are 0), c a functional of
  /// system vectors, s the constraint's scale. The tolerance is relative to ||[r; s rho]|| (at least
  /// the settings' own); the constraint holds exactly afterwards. aF: the factors' F^-1 f (a system
  /// vector), an estimate of K^-1 f. Collective; every rank gets dq, dl and aF.
  LinearSolveReport solveBordered(const Eigen::VectorXd& f, const Eigen::VectorXd& r, const LinearFunctional& c, double cl, double s,
                                  double rho, double tolerance, Eigen::VectorXd& dq, double& dl, Eigen::VectorXd& aF);

  /// Elements this rank computes (those touching its rows), in increasing order.
  const std::vector<std::size_t>& localElements() const;
  /// Elements this rank counts in sums over elements (each element on exactly one rank).
  const std::vector<std::size_t>& countedElements() const;
  const DofLayout& layout() const;
  double assemblySeconds() const;  // of the last assemble()
  double graphSeconds() const;     // of the construction
  /// DOFs without any stiffness in the last assembly (held at zero).
  long long heldDofs() const;
  /// Nodes whose own 6x6 block was singular in the last assembly (a local mechanism), held by a
  /// spring along the null direction.
  long long heldMechanisms() const;
  /// Removes from an equation-numbered force (e.g. an out-of-balance) its parts along the held
  /// mechanisms' null directions (last assembly): the springs take them, as supports take their
  /// reactions. Without this a particle's own weight along its mechanism was an out-of-balance that
  /// no iteration could remove (a Da beam with a 30 mm band failed its self-weight step).
  void removeHeldMechanismLoads(Eigen::VectorXd& equations) const;
  /// Forgets the reused Cholesky factors: the next solve factorizes anew (tests of the renewal rule).
  void renewFactors();
  /// The reused Cholesky factors as a checkpoint keeps them (CG+Cholesky, GMRES+Cholesky): the
  /// gathered values they factorize (rank 0; empty elsewhere) and the renewal rule's state, so that
  /// a resumed run factorizes the same values and takes the same solves as if never stopped.
  struct ReusedFactors {
    bool present = false;          // factors existed
    std::vector<double> values;    // rank 0
    bool refactorNext = false;
    double cycleIterations = 0;
    long long cycleColumns = 0;
  };
  ReusedFactors reusedFactors() const;
  /// Restores them (collective; `values` needed on rank 0 only).
  void restoreReusedFactors(const ReusedFactors& factors);
  /// Numeric factorizations done so far (direct solvers and Cholesky preconditioners).
  long long factorizations() const;
  /// Seconds spent so far in numeric factorizations and in Krylov solves (preconditioner
  /// applications included), and the Krylov iterations of those solves.
  double factorizationSeconds() const;
  double krylovSeconds() const;
  long long krylovIterations() const;
  /// The factorization cost (in Krylov iterations) that FactorReuse::Cost weighs: the setting or
  /// the estimate; 0 before the first factorization or for other solvers.
  double factorizationCost() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mesofrac::coupling
