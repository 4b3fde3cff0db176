#pragma once
// The Newton direction of the bordered system of path following (BorderedGroup) in one Krylov
// solve on rank 0, instead of two solves with K (K a = f, K b = r; dl from the constraint):
//     [ K      -f     ] [dq]   [ r     ]
//     [ s c^T   s c_l ] [dl] = [ s rho ]
// GMRES, right-preconditioned by the bordering of Cholesky factors F of (an earlier) K:
//     P^-1 [y; mu] = [F^-1 y + nu a_F; nu],  a_F = F^-1 f,  nu = (mu / s - c . F^-1 y) / (c . a_F + c_l),
// the exact inverse of the bordered matrix when K = F, so the border costs the Krylov solver about
// one iteration, not a second solve (a_F is one triangular solve per call). After the solve the
// constraint is made to hold exactly (dq += d a_F, dl += d), as the two-solve direction does.
// Serial (rank 0 alone, on the root copy of the operator); internal to the coupling library.
#include <Tpetra_CrsMatrix_decl.hpp>

#include <vector>

namespace mesofrac::coupling {

class DirectSolver;

struct BorderedKrylovProblem {
  Teuchos::RCP<const Tpetra::CrsMatrix<double>> k;  // on a serial map (rank 0)
  const DirectSolver* factors = nullptr;            // Cholesky factors, on rank 0
  std::vector<double> f, c, r;                      // load, constraint coefficients, residual (n each)
  double cl = 0, s = 1, rho = 0;
  double tolerance = 1e-7;  // of ||residual|| / ||[r; s rho]||
  int maxIterations = 100;
  bool flexible = false;    // flexible GMRES (a preconditioner exact only to float round-off)
};

struct BorderedKrylovResult {
  std::vector<double> dq;  // n
  double dl = 0;
  std::vector<double> aF;  // F^-1 f (n): an estimate of K^-1 f
  int iterations = 0;
  bool converged = false;
};

/// dq from the initial guess 0. Throws what the factors' solve throws.
BorderedKrylovResult solveBorderedOnRoot(const BorderedKrylovProblem& problem);

}  // namespace mesofrac::coupling
