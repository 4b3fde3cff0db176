// The Trilinos side of the elastic solve (Stratimikos here already registers Amesos2; Ifpack2 and
// MueLu are added below). This translation unit includes Tpetra, Thyra and
// Stratimikos (and through them Amesos2/KLU2): it must never include CGAL.
#include "mesofrac/coupling/elastic_solver.hpp"

#include <Amesos2.hpp>
#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Thyra_Ifpack2PreconditionerFactory.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Vector.hpp>

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>
#include <set>
#include <stdexcept>

namespace mesofrac::coupling {

namespace {

using Map = Tpetra::Map<>;
using Graph = Tpetra::CrsGraph<>;
using Matrix = Tpetra::CrsMatrix<double>;
using Vector = Tpetra::Vector<double>;
using MultiVector = Tpetra::MultiVector<double>;
using LO = Map::local_ordinal_type;
using GO = Map::global_ordinal_type;
using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Teuchos::RCP<Teuchos::ParameterList> solverParameters(LinearSolverChoice choice, double tolerance,
                                                      const Teuchos::RCP<MultiVector>& nullspace) {
  auto p = Teuchos::rcp(new Teuchos::ParameterList("Linear Solver"));
  p->set("Linear Solver Type", "Belos");
  auto& belos = p->sublist("Linear Solver Types").sublist("Belos");
  const std::string krylov = choice == LinearSolverChoice::GmresMueLu ? "Pseudo Block GMRES" : "Pseudo Block CG";
  belos.set("Solver Type", krylov);
  auto& settings = belos.sublist("Solver Types").sublist(krylov);
  settings.set("Convergence Tolerance", tolerance);
  settings.set("Maximum Iterations", 5000);
  if (choice == LinearSolverChoice::GmresMueLu) settings.set("Num Blocks", 200);
  if (choice == LinearSolverChoice::CgMueLu || choice == LinearSolverChoice::GmresMueLu) {
    p->set("Preconditioner Type", "MueLu");
    auto& mueLu = p->sublist("Preconditioner Types").sublist("MueLu");
    mueLu.set("verbosity", "none");
    mueLu.set("number of equations", 6);
    // Not KLU2 on the coarse level: Amesos2 KLU2 is unreliable on several ranks here (solveDirect).
    mueLu.set("coarse: type", "RELAXATION");
    mueLu.sublist("coarse: params").set("relaxation: type", "Symmetric Gauss-Seidel");
    mueLu.sublist("coarse: params").set("relaxation: sweeps", 4);
    mueLu.set("Nullspace", nullspace);
  } else {
    p->set("Preconditioner Type", "Ifpack2");
    auto& ifpack2 = p->sublist("Preconditioner Types").sublist("Ifpack2");
    ifpack2.set("Prec Type", "RELAXATION");
    ifpack2.sublist("Ifpack2 Settings").set("relaxation: type", "Symmetric Gauss-Seidel");
  }
  return p;
}

// KLU2 through Amesos2 on a serial copy of the system on rank 0, the solution broadcast back.
// (On the distributed matrix, Amesos2 KLU2 of Trilinos 13.2 returned solutions with a large
// residual on 2 ranks here, directly and through Stratimikos; on one rank it is exact.)
void solveDirect(const Matrix& matrix, const Vector& rhs, Vector& x, MPI_Comm mpiComm) {
  const auto rowMap = matrix.getRowMap();
  const auto comm = rowMap->getComm();
  const Tpetra::global_size_t n = rowMap->getGlobalNumElements();
  const auto rootMap = Teuchos::rcp(new Map(n, comm->getRank() == 0 ? n : 0, 0, comm));
  Tpetra::Import<> toRoot(rowMap, rootMap);
  Matrix gathered(rootMap, 0);
  gathered.doImport(matrix, toRoot, Tpetra::INSERT);
  gathered.fillComplete(rootMap, rootMap);
  Vector gatheredRhs(rootMap);
  gatheredRhs.doImport(rhs, toRoot, Tpetra::INSERT);
  std::vector<double> solution(n);
  if (comm->getRank() == 0) {
    const auto self = Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF));
    const auto serialMap = Teuchos::rcp(new Map(n, 0, self));
    auto serial = Teuchos::rcp(new Matrix(serialMap, gathered.getGlobalMaxNumRowEntries()));
    Teuchos::Array<GO> cols(gathered.getGlobalMaxNumRowEntries());
    Teuchos::Array<double> vals(gathered.getGlobalMaxNumRowEntries());
    for (GO row = 0; row < static_cast<GO>(n); ++row) {
      std::size_t count = 0;
      gathered.getGlobalRowCopy(row, cols(), vals(), count);
      serial->insertGlobalValues(row, cols(0, count), vals(0, count));
    }
    serial->fillComplete();
    auto b = Teuchos::rcp(new Vector(serialMap)), y = Teuchos::rcp(new Vector(serialMap));
    const auto data = gatheredRhs.getData(0);
    for (std::size_t i = 0; i < n; ++i) b->replaceLocalValue(static_cast<LO>(i), data[i]);
    auto direct = Amesos2::create<Matrix, MultiVector>("KLU2", serial, y, b);
    direct->symbolicFactorization();
    direct->numericFactorization();
    direct->solve();
    const auto result = y->getData(0);
    std::copy(result.begin(), result.end(), solution.begin());
  }
  MPI_Bcast(solution.data(), static_cast<int>(n), MPI_DOUBLE, 0, mpiComm);
  for (std::size_t i = 0; i < rowMap->getNodeNumElements(); ++i)
    x.replaceLocalValue(static_cast<LO>(i), solution[static_cast<std::size_t>(rowMap->getGlobalElement(static_cast<LO>(i)))]);
}

// Belos CG with MueLu or Ifpack2, configured through a Stratimikos parameter list.
void solveIterative(const Teuchos::RCP<Matrix>& matrix, const Teuchos::RCP<Vector>& rhs, const Teuchos::RCP<Vector>& x,
                    LinearSolverChoice choice, double tolerance, const Teuchos::RCP<MultiVector>& nullspace,
                    ElasticSolution& out) {
  Stratimikos::DefaultLinearSolverBuilder builder;
  builder.setPreconditioningStrategyFactory(
      Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>, Thyra::Ifpack2PreconditionerFactory<Matrix>>(),
      "Ifpack2");
  Stratimikos::enableMueLu<LO, GO, Map::node_type>(builder);
  builder.setParameterList(solverParameters(choice, tolerance, nullspace));
  auto factory = builder.createLinearSolveStrategy("");
  auto op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double>>(matrix));
  auto solver = Thyra::linearOpWithSolve(*factory, op);
  auto thyraX = Thyra::createVector(x);
  auto thyraB = Thyra::createConstVector(Teuchos::rcp_implicit_cast<const Vector>(rhs));
  const Thyra::SolveStatus<double> status = solver->solve(Thyra::NOTRANS, *thyraB, thyraX.ptr());
  out.converged = status.solveStatus == Thyra::SOLVE_STATUS_CONVERGED;
  if (!status.extraParameters.is_null() && status.extraParameters->isParameter("Belos/Iteration Count"))
    out.iterations = status.extraParameters->get<int>("Belos/Iteration Count");
}

// Gathers the solution to every rank, in the original particle order and with unscaled rotations.
void gatherSolution(const Vector& x, const StiffnessModel& model, const std::vector<GO>& newId, double scale,
                    MPI_Comm mpiComm, ElasticSolution& out) {
  int size = 1;
  MPI_Comm_size(mpiComm, &size);
  const std::size_t n = model.nodeCount();
  const auto values = x.getData(0);
  std::vector<int> counts(static_cast<std::size_t>(size)), displs(static_cast<std::size_t>(size));
  const int mine = static_cast<int>(values.size());
  MPI_Allgather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, mpiComm);
  for (int r = 1; r < size; ++r) displs[static_cast<std::size_t>(r)] = displs[static_cast<std::size_t>(r - 1)] + counts[static_cast<std::size_t>(r - 1)];
  std::vector<double> all(6 * n);
  MPI_Allgatherv(values.getRawPtr(), mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, mpiComm);
  out.dofs.resize(static_cast<Eigen::Index>(6 * n));
  for (std::size_t p = 0; p < n; ++p)
    for (int d = 0; d < 6; ++d)
      out.dofs[static_cast<Eigen::Index>(6 * p + d)] = all[static_cast<std::size_t>(6 * newId[p] + d)] / (d >= 3 ? scale : 1.0);
}

}  // namespace

ElasticSolution solveElastic(const StiffnessModel& model, const std::vector<PrescribedDof>& prescribed,
                             LinearSolverChoice choice, double tolerance, MPI_Comm mpiComm) {
  const auto start = Clock::now();
  auto comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpiComm));
  const int rank = comm->getRank(), size = comm->getSize();
  const std::size_t n = model.nodeCount();
  const double scale = model.rotationScale();

  // Spatial partition: particles ordered by x (ties by index), equal slabs per rank.
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return model.nodePositions()[static_cast<std::size_t>(a)].x() < model.nodePositions()[static_cast<std::size_t>(b)].x(); });
  std::vector<GO> newId(n);
  for (std::size_t k = 0; k < n; ++k) newId[static_cast<std::size_t>(order[k])] = static_cast<GO>(k);
  const GO begin = static_cast<GO>(n * static_cast<std::size_t>(rank) / static_cast<std::size_t>(size));
  const GO end = static_cast<GO>(n * static_cast<std::size_t>(rank + 1) / static_cast<std::size_t>(size));
  auto owned = [&](int particle) { const GO g = newId[static_cast<std::size_t>(particle)]; return g >= begin && g < end; };
  const auto rowMap = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(6 * n), static_cast<std::size_t>(6 * (end - begin)), 0, comm));

  // Prescribed values in scaled DOFs (rotations times the length scale).
  std::map<GO, double> fixed;
  for (int node : model.nodesWithoutRotations())
    for (int d = 3; d < 6; ++d) fixed[6 * newId[static_cast<std::size_t>(node)] + d] = 0.0;
  for (const auto& p : prescribed) {
    if (p.particle < 0 || static_cast<std::size_t>(p.particle) >= n || p.dof < 0 || p.dof > 5)
      throw std::invalid_argument("elastic solve: a prescribed DOF refers to no particle or DOF");
    fixed[6 * newId[static_cast<std::size_t>(p.particle)] + p.dof] = p.dof >= 3 ? p.value * scale : p.value;
  }

  // Graph, built once: the rows of an owned node couple to every node it shares an element with.
  std::vector<std::set<GO>> partners(static_cast<std::size_t>(end - begin));
  for (GO g = begin; g < end; ++g) partners[static_cast<std::size_t>(g - begin)].insert(g);
  std::vector<std::size_t> local;  // elements this rank computes
  for (std::size_t e = 0; e < model.elementCount(); ++e) {
    const std::vector<int> nodes = model.elementNodes(e);
    bool mine = false;
    for (int a : nodes) mine = mine || owned(a);
    if (!mine) continue;
    local.push_back(e);
    for (int a : nodes)
      if (owned(a))
        for (int b : nodes) partners[static_cast<std::size_t>(newId[static_cast<std::size_t>(a)] - begin)].insert(newId[static_cast<std::size_t>(b)]);
  }
  Teuchos::Array<std::size_t> entries(static_cast<std::size_t>(6 * (end - begin)));
  for (GO g = begin; g < end; ++g)
    for (int d = 0; d < 6; ++d) entries[static_cast<std::size_t>(6 * (g - begin) + d)] = 6 * partners[static_cast<std::size_t>(g - begin)].size();
  auto graph = Teuchos::rcp(new Graph(rowMap, entries()));
  for (GO g = begin; g < end; ++g) {
    Teuchos::Array<GO> cols;
    for (GO q : partners[static_cast<std::size_t>(g - begin)])
      for (int d = 0; d < 6; ++d) cols.push_back(6 * q + d);
    for (int d = 0; d < 6; ++d) graph->insertGlobalIndices(6 * g + d, cols());
  }
  graph->fillComplete();

  // Values: scaled contact stiffnesses, prescribed DOFs eliminated symmetrically.
  auto matrix = Teuchos::rcp(new Matrix(graph));
  auto rhs = Teuchos::rcp(new Vector(rowMap));
  for (std::size_t e : local) {
    const std::vector<int> nodes = model.elementNodes(e);
    const int m = static_cast<int>(6 * nodes.size());
    Eigen::MatrixXd ke = model.elementStiffness(e);
    for (int i = 0; i < m; ++i)
      if (i % 6 >= 3) {
        ke.row(i) /= scale;
        ke.col(i) /= scale;
      }
    std::vector<GO> dofs(static_cast<std::size_t>(m));
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (int d = 0; d < 6; ++d) dofs[6 * a + static_cast<std::size_t>(d)] = 6 * newId[static_cast<std::size_t>(nodes[a])] + d;
    for (int i = 0; i < m; ++i) {
      const GO row = dofs[static_cast<std::size_t>(i)];
      if (row < 6 * begin || row >= 6 * end || fixed.count(row)) continue;
      double shift = 0;
      for (int j = 0; j < m; ++j) {
        const auto f = fixed.find(dofs[static_cast<std::size_t>(j)]);
        if (f != fixed.end()) {
          shift += ke(i, j) * f->second;
          continue;
        }
        const double v = ke(i, j);
        if (v != 0) matrix->sumIntoGlobalValues(row, Teuchos::tuple<GO>(dofs[static_cast<std::size_t>(j)]), Teuchos::tuple<double>(v));
      }
      if (shift != 0) rhs->sumIntoGlobalValue(row, -shift);
    }
  }
  for (const auto& [dof, value] : fixed)
    if (dof >= 6 * begin && dof < 6 * end) {
      matrix->sumIntoGlobalValues(dof, Teuchos::tuple<GO>(dof), Teuchos::tuple<double>(1.0));
      rhs->replaceGlobalValue(dof, value);
    }
  matrix->fillComplete();

  // Rigid-body modes in the scaled DOFs, for MueLu's smoothed aggregation.
  auto nullspace = Teuchos::rcp(new MultiVector(rowMap, 6));
  for (std::size_t p = 0; p < n; ++p) {
    if (!owned(static_cast<int>(p))) continue;
    const Eigen::Vector3d& x = model.nodePositions()[p];
    const GO g = 6 * newId[p];
    for (int d = 0; d < 3; ++d) nullspace->replaceGlobalValue(g + d, d, 1.0);
    // Rotation about axis a: u = e_a x x, theta = e_a (scaled by the length).
    const double rot[3][3] = {{0, -x.z(), x.y()}, {x.z(), 0, -x.x()}, {-x.y(), x.x(), 0}};
    for (int a = 0; a < 3; ++a) {
      for (int d = 0; d < 3; ++d) nullspace->replaceGlobalValue(g + d, 3 + a, rot[d][a]);
      nullspace->replaceGlobalValue(g + 3 + a, 3 + a, scale);
    }
  }
  ElasticSolution out;
  out.globalDofs = static_cast<long long>(6 * n);
  out.assemblySeconds = secondsSince(start);

  const auto solveStart = Clock::now();
  auto x = Teuchos::rcp(new Vector(rowMap));
  if (choice == LinearSolverChoice::DirectKlu2) {
    solveDirect(*matrix, *rhs, *x, mpiComm);
    out.converged = true;
  } else {
    solveIterative(matrix, rhs, x, choice, tolerance, nullspace, out);
  }
  out.solveSeconds = secondsSince(solveStart);
  gatherSolution(*x, model, newId, scale, mpiComm, out);
  return out;
}

}  // namespace mesofrac::coupling

