#pragma once
// Linear elastic solve of a model over MPI: a spatial partition of the nodes (slabs along x of
// equal node count), a Tpetra graph and matrix assembled from the elements (each rank computes the
// elements touching its nodes and inserts only its own rows), Dirichlet
// conditions eliminated symmetrically, and a solver from a Stratimikos parameter list (Belos CG or
// GMRES with MueLu or Ifpack2, or Amesos2 KLU2). Rotational DOFs are scaled by the model's rotation
// length so translations and rotations have one magnitude. Light header: Trilinos stays in the .cpp.
#include <mpi.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesofrac/coupling/stiffness_model.hpp"

namespace mesofrac::coupling {

struct PrescribedDof {
  int particle = 0;
  int dof = 0;  // 0..2 translation x, y, z; 3..5 rotation about x, y, z
  double value = 0;
};

enum class LinearSolverChoice { DirectKlu2, CgMueLu, CgIfpack2, GmresMueLu };

struct ElasticSolution {
  Eigen::VectorXd dofs;  // 6 per particle (translations, rotations), same on every rank
  int iterations = 0;    // Krylov iterations (0 for the direct solver)
  double assemblySeconds = 0, solveSeconds = 0;
  long long globalDofs = 0;
  bool converged = false;
};

/// Solves K q = 0 with the prescribed DOFs. The result does not depend on the number of ranks
/// (up to the solver tolerance for iterative solvers).
ElasticSolution solveElastic(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
                             LinearSolverChoice solver, double tolerance, MPI_Comm comm);

}  // namespace mesofrac::coupling
