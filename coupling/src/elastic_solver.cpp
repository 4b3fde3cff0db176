#include "mesofrac/coupling/elastic_solver.hpp"

#include "mesofrac/core/stopwatch.hpp"

namespace mesofrac::coupling {

ElasticSolution solveElastic(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
                             LinearSolverChoice solver, double tolerance, MPI_Comm comm, const Eigen::VectorXd& loads) {
  const core::Stopwatch start;
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  const DofLayout layout(model, prescribed, {}, ranks);
  LinearSystem system(model, layout, {solver, tolerance, 5000}, comm);
  system.assemble(model);
  ElasticSolution out;
  out.assemblySeconds = start.seconds();
  const Eigen::VectorXd f = loads.size() ? layout.pad(loads) : Eigen::VectorXd::Zero(layout.equationCount());
  std::vector<Eigen::VectorXd> q;
  const LinearSolveReport report = system.solve({f}, {1.0}, q);
  out.dofs = q[0].head(static_cast<Eigen::Index>(6 * model.nodeCount()));
  out.iterations = report.iterations;
  out.converged = report.converged;
  out.solveSeconds = report.seconds;
  out.globalDofs = 6 * static_cast<long long>(model.nodeCount());
  return out;
}

}  // namespace mesofrac::coupling
