#pragma once
// One linear elastic solve of a model (a LinearSystem assembled once and solved once): used by the
// elastic identification, the tests and the benchmarks.
#include <mpi.h>

#include <Eigen/Core>
#include <vector>

#include "mesofrac/coupling/linear_system.hpp"

namespace mesofrac::coupling {

struct ElasticSolution {
  Eigen::VectorXd dofs;  // 6 per model node (translations, rotations), same on every rank
  int iterations = 0;    // Krylov iterations (0 for the direct solver)
  double assemblySeconds = 0, solveSeconds = 0;
  long long globalDofs = 0;
  bool converged = false;
};

/// Solves K q = f with the prescribed DOFs (f = 0 unless given: 6 per model node). The result does
/// not depend on the number of ranks (up to the solver tolerance for iterative solvers).
ElasticSolution solveElastic(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
                             LinearSolverChoice solver, double tolerance, MPI_Comm comm,
                             const Eigen::VectorXd& loads = Eigen::VectorXd());

}  // namespace mesofrac::coupling
