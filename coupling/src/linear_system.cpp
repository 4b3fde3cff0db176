// The Trilinos side of mesofrac's linear algebra (Stratimikos here already registers Amesos2;
// Ifpack2 and MueLu are added below). This translation unit includes Tpetra, Thyra and
// Stratimikos (and through them Amesos2/KLU2): it must never include CGAL.
#include "mesofrac/coupling/linear_system.hpp"

#include "direct_solver.hpp"
#include "bordered_krylov.hpp"
#include "root_errors.hpp"

#include <Stratimikos_DefaultLinearSolverBuilder.hpp>
#include <Stratimikos_MueLuHelpers.hpp>
#include <Teuchos_AbstractFactoryStd.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Thyra_Ifpack2PreconditionerFactory.hpp>
#include <Thyra_DefaultPreconditioner.hpp>
#include <Thyra_LinearOpWithSolveFactoryHelpers.hpp>
#include <Thyra_TpetraThyraWrappers.hpp>
#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <cstdlib>
#include <Eigen/Eigenvalues>
#include "mesofrac/core/stopwatch.hpp"
#include <cmath>
#include <string>
#include <Tpetra_Vector.hpp>
#include <stdexcept>

namespace mesofrac::coupling {

namespace {

using Map = Tpetra::Map<>;
using Graph = Tpetra::CrsGraph<>;
using Matrix = Tpetra::CrsMatrix<double>;
using MultiVector = Tpetra::MultiVector<double>;
using LO = Map::local_ordinal_type;
using GO = Map::global_ordinal_type;

// How much faster per flop Tacho's supernodal factorization (dense blocks, BLAS 3) runs than a
// preconditioned Krylov iteration (triangular solves, BLAS 2, and sparse products).
constexpr double kFactorizationFlopRateOverSolves = 4.7;


// Concatenates every rank's run of doubles on every rank (or on rank 0), in rank order: MPI_Allgatherv
// (MPI_Gatherv) with the run lengths gathered once, for as many vectors of the same lengths as needed.
class RankOrderGather {
 public:
  RankOrderGather(int mine, MPI_Comm comm) : mine_(mine), comm_(comm) {
    int size = 1;
    MPI_Comm_size(comm, &size);
    counts_.resize(static_cast<std::size_t>(size));
    displs_.assign(static_cast<std::size_t>(size), 0);
    MPI_Allgather(&mine_, 1, MPI_INT, counts_.data(), 1, MPI_INT, comm);
    for (std::size_t r = 1; r < counts_.size(); ++r) displs_[r] = displs_[r - 1] + counts_[r - 1];
  }
  int total() const { return displs_.back() + counts_.back(); }
  void operator()(const double* mine, double* all) const {
    MPI_Allgatherv(mine, mine_, MPI_DOUBLE, all, counts_.data(), displs_.data(), MPI_DOUBLE, comm_);
  }
  // The same on rank 0 only (`all` is not touched elsewhere).
  void toRoot(const double* mine, double* all) const {
    MPI_Gatherv(mine, mine_, MPI_DOUBLE, all, counts_.data(), displs_.data(), MPI_DOUBLE, 0, comm_);
  }

 private:
  int mine_;
  MPI_Comm comm_;
  std::vector<int> counts_, displs_;
};

// Every rank's (row, 6x6 matrix) pairs on every rank, in rank order.
std::vector<std::pair<long long, Eigen::Matrix<double, 6, 6>>> gatherProjectors(
    const std::vector<std::pair<long long, Eigen::Matrix<double, 6, 6>>>& mine, MPI_Comm comm) {
  std::vector<double> packed;
  for (const auto& [row, p] : mine) {
    packed.push_back(static_cast<double>(row));
    packed.insert(packed.end(), p.data(), p.data() + 36);
  }
  const RankOrderGather gather(static_cast<int>(packed.size()), comm);
  std::vector<double> all(static_cast<std::size_t>(gather.total()));
  gather(packed.data(), all.data());
  std::vector<std::pair<long long, Eigen::Matrix<double, 6, 6>>> out;
  for (std::size_t k = 0; k + 37 <= all.size(); k += 37)
    out.emplace_back(static_cast<long long>(all[k]), Eigen::Map<const Eigen::Matrix<double, 6, 6>>(all.data() + k + 1));
  return out;
}

Teuchos::RCP<Teuchos::ParameterList> solverParameters(const LinearSolverSettings& s, const Teuchos::RCP<MultiVector>& nullspace) {
  auto p = Teuchos::rcp(new Teuchos::ParameterList("Linear Solver"));
  p->set("Linear Solver Type", "Belos");
  auto& belos = p->sublist("Linear Solver Types").sublist("Belos");
  const bool gmres = s.choice == LinearSolverChoice::GmresMueLu || s.choice == LinearSolverChoice::GmresCholesky;
  const bool cholesky = s.choice == LinearSolverChoice::GmresCholesky || s.choice == LinearSolverChoice::CgCholesky;
  // Single-precision factors are a preconditioner that is linear only to float round-off:
  // right-preconditioned GMRES, which applies it once more to the final combination, then stalls
  // at about that accuracy, flexible GMRES (which keeps every preconditioned vector) does not.
  const bool flexible = s.choice == LinearSolverChoice::GmresCholesky && s.factorPrecision == LinearSolverSettings::FactorPrecision::Single;
  const std::string krylov = flexible ? "Block GMRES" : gmres ? "Pseudo Block GMRES" : "Pseudo Block CG";
  belos.set("Solver Type", krylov);
  auto& settings = belos.sublist("Solver Types").sublist(krylov);
  settings.set("Convergence Tolerance", s.tolerance);
  settings.set("Maximum Iterations", s.maxIterations);
  // Relative to the right-hand side, so a good initial guess (the previous iteration's solution)
  // saves iterations instead of tightening the target.
  settings.set("Implicit Residual Scaling", "Norm of RHS");
  settings.set("Explicit Residual Scaling", "Norm of RHS");
  if (gmres) settings.set("Num Blocks", 200);
  if (flexible) settings.set("Flexible Gmres", true);
  if (cholesky) {
    p->set("Preconditioner Type", "None");  // ours, given with the operator (FactorsAsOperator)
  } else if (s.choice == LinearSolverChoice::CgMueLu || gmres) {
    p->set("Preconditioner Type", "MueLu");
    auto& mueLu = p->sublist("Preconditioner Types").sublist("MueLu");
    mueLu.set("verbosity", s.verbose ? "medium" : "none");
    mueLu.set("number of equations", 6);
    // Not KLU2 on the coarse level: Amesos2 KLU2 is unreliable on several ranks here (DirectSolver).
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

bool isDirect(LinearSolverChoice c) { return c == LinearSolverChoice::DirectKlu2 || c == LinearSolverChoice::DirectCholesky; }

// The position in the CSR values of local column `lcol` of local row `lrow` (a fill-complete local
// graph); `what` names the entry in the error when it is not in the graph.
template <class LocalGraph>
std::size_t csrPosition(const LocalGraph& graph, std::size_t lrow, LO lcol, const char* what) {
  const auto end = graph.row_map(lrow + 1);
  auto k = graph.row_map(lrow);
  while (k < end && graph.entries(k) != lcol) ++k;
  if (k == end) throw std::logic_error(std::string("linear system: ") + what + " outside the graph");
  return static_cast<std::size_t>(k);
}

}  // namespace

struct LinearSystem::Impl {
  const DofLayout& layout;
  LinearSolverSettings settings;
  MPI_Comm mpiComm;
  Teuchos::RCP<const Teuchos::Comm<int>> comm;
  int rank = 0;
  double scale = 1;
  GO first = 0, end = 0;
  Teuchos::RCP<const Map> rowMap;
  Teuchos::RCP<Graph> graph;
  Teuchos::RCP<Matrix> matrix;
  Teuchos::RCP<MultiVector> nullspace;
  std::vector<double> shift;  // K_fp q_p on the owned rows (scaled), prescribed factor 1
  std::vector<std::size_t> local, counted;
  double graphSeconds = 0, assemblySeconds = 0;
  bool assembled = false;
  long long heldDofs = 0;
  long long mechanisms = 0;  // nodes with a singular block, held by a spring (last assembly)
  std::vector<GO> held;  // owned rows without stiffness in the last assembly
  std::vector<std::pair<GO, Eigen::Matrix<double, 6, 6>>> mechanismProjectors;  // every rank's, last assembly
  // Solver state for the current matrix values.
  Teuchos::RCP<Thyra::LinearOpWithSolveFactoryBase<double>> factory;
  Teuchos::RCP<Thyra::LinearOpWithSolveBase<double>> lows;
  std::unique_ptr<DirectSolver> direct;
  // CG+Cholesky and GMRES+Cholesky: Cholesky factors of the preconditioner matrix (GMRES+Cholesky:
  // the matrix given to assemblePreconditioner; otherwise the operator itself), possibly of an
  // earlier assembly (settings.reuseFactors).
  Teuchos::RCP<Matrix> preconditionerMatrix;
  std::unique_ptr<DirectSolver> preconditionerFactors;
  Teuchos::RCP<FactorsAsOperator> preconditioner;
  bool preconditionerFresh = false;       // assemblePreconditioner() since the last assemble()
  bool preconditionerIsOperator = false;  // none was given: the operator's own factors precondition
  bool factorsCurrent = false;            // the factors are those of the current assembly
  bool refactorNext = true;               // the last solve took too many iterations (or none yet)
  long long factorizations = 0;
  double factorizationSeconds = 0, krylovSeconds = 0;
  long long krylovIterations = 0;
  // FactorReuse::Cost: the factorization's cost (Krylov iterations), and the iterations and
  // right-hand sides solved with the current factors.
  double factorizationCost = 0;
  double cycleIterations = 0;
  long long cycleColumns = 0;
  // Whether the next solve should have new factors, after a converged solve of `columns`
  // right-hand sides in `iterations` Krylov iterations with the current ones.
  bool factorsWornOut(int iterations, std::size_t columns);
  // A Cholesky-preconditioned Krylov solve of `columns` right-hand sides under the reuse rule: new
  // factors when the rule asked for them, the root copy brought up to date, krylov() run (it returns
  // iterations and convergence), run again with fresh factors when it failed with old ones, and the
  // factors judged afterwards. The report's factorizations, iterations and convergence.
  template <class Krylov>
  LinearSolveReport solveWithReusedFactors(std::size_t columns, Krylov&& krylov);
  void removeHeldMechanismLoads(Eigen::VectorXd& equations) const;
  // Column `column` of rhs: a load (system vector) on the owned rows, scaled, the prescribed DOFs at
  // factor times their values, the held DOFs at 0.
  void rightHandSide(const Eigen::VectorXd& load, double factor, MultiVector& rhs, std::size_t column) const;
  // Scaled equation values (all n) back to a system vector with unscaled rotations.
  Eigen::VectorXd toSystemVector(const double* scaledEquations) const;
  // CG+Cholesky and GMRES+Cholesky iterate on rank 0 alone, on a serial copy of the operator (the
  // factors are there anyway, and their triangular solves dominate): no reduction involves the
  // partition, so the iterates, like the assembled rows, are the same bit for bit on any number of
  // ranks. The other ranks wait for the solution.
  std::shared_ptr<const GatheredPattern> rootPattern;  // every rank (the gather is collective); the factors' too
  Teuchos::RCP<const Map> rootMap;               // rank 0: all rows, on MPI_COMM_SELF
  Teuchos::RCP<Matrix> rootMatrix;               // rank 0
  std::vector<std::size_t> rootPositions;        // rank 0: each gathered entry's place in rootMatrix's values
  bool rootCurrent = false;  // rootMatrix holds the last assembly's values

  bool choleskyPreconditioned() const {
    return settings.choice == LinearSolverChoice::GmresCholesky || settings.choice == LinearSolverChoice::CgCholesky;
  }
  // Factors of the current preconditioner matrix and a Thyra solver preconditioned by them.
  void factorPreconditioner();
  // The root copy's pattern (once) and its values from the operator (after each assembly).
  void setUpRootCopy();
  void copyOperatorToRoot();
  void setUpPreconditionedSolver();
  // Krylov solves of every column of rhs into x (x holds the initial guesses).
  // (columnTolerances as in LinearSystem::solve).
  LinearSolveReport krylovSolve(const MultiVector& rhs, MultiVector& x, const std::vector<double>& columnTolerances) const;
  // The same on rank 0's copy: b and x are n x k, column by column, in equation order (b on rank
  // 0 only; x, the initial guesses there, is the solution on every rank afterwards). Collective.
  LinearSolveReport rootKrylovSolve(const std::vector<double>& b, std::vector<double>& x, std::size_t k,
                                    const std::vector<double>& columnTolerances);

  // Refill cache (the graph never changes): the sum of the model's constant elements (the hex8
  // region) in CSR value order with its prescribed-DOF shift, taken at the first assembly of that
  // model, and for every other local element the CSR position of each of its entries
  // (kSkip: a row not owned or an identity row; kShift: an identity column).
  static constexpr int kSkip = -1, kShift = -2;
  const StiffnessModel* cachedModel = nullptr;
  std::vector<double> constantValues, constantShift;
  std::vector<std::size_t> variableElements, variableStart;
  std::vector<long long> variableOffsets;
  std::vector<GO> variableTargets;  // the variable elements' equation targets, one after the other
  std::vector<std::size_t> targetStart;  // where each variable element's targets begin
  // The constant sum plus the variable elements at rest in the committed state (restSet, per
  // variable element): a function of the committed state alone, so a resumed run has the same.
  std::vector<char> restSet;
  std::vector<double> restValues, restShift;
  std::vector<long long> entryOffsets(const Matrix& matrix, const std::vector<GO>& targets) const;
  // Adds the element matrix ke (equations `targets`, one per row of ke; CSR positions `offsets`) to
  // the values and its coupling to prescribed DOFs to `shift`.
  template <class Values>
  void addElement(Values& values, const GO* targets, const Eigen::MatrixXd& ke, const long long* offsets,
                  std::vector<double>& shift) const {
    const auto m = static_cast<std::size_t>(ke.rows());
    for (std::size_t i = 0; i < m; ++i) {
      const double si = 1.0 / scaleOf(targets[i]);
      for (std::size_t j = 0; j < m; ++j) {
        const long long o = offsets[i * m + j];
        if (o == kSkip) break;  // the whole row is skipped
        const double v = ke(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) * si / scaleOf(targets[j]);
        if (o >= 0) values(static_cast<std::size_t>(o)) += v;
        else shift[static_cast<std::size_t>(targets[i] - first)] += v * layout.prescribedValue(targets[j]) * scaleOf(targets[j]);
      }
    }
  }

  struct Filled {
    std::vector<double> shift;
    std::vector<GO> held;
    long long heldDofs = 0, mechanisms = 0;
    // Per held mechanism (its node's first row): the projector onto its null directions (scaled).
    std::vector<std::pair<GO, Eigen::Matrix<double, 6, 6>>> mechanismProjectors;
  };
  void fill(Matrix& matrix, const StiffnessModel& model, Filled& out);
  void holdUnstiffened(Matrix& matrix, Filled& out) const;

  Impl(const DofLayout& l, LinearSolverSettings s, MPI_Comm c) : layout(l), settings(s), mpiComm(c) {}

  bool singleFactors() const { return settings.factorPrecision == LinearSolverSettings::FactorPrecision::Single; }
  double scaleOf(long long eq) const { return eq % 6 >= 3 ? scale : 1.0; }
  bool owns(long long eq) const { return eq >= first && eq < end; }
  // Equation targets of an element's 6 n DOFs.
  std::vector<GO> targets(const std::vector<int>& nodes) const {
    std::vector<GO> t(6 * nodes.size());
    for (std::size_t a = 0; a < nodes.size(); ++a)
      for (int d = 0; d < 6; ++d) t[6 * a + static_cast<std::size_t>(d)] = layout.target(nodes[a], d);
    return t;
  }
};

LinearSystem::LinearSystem(const StiffnessModel& model, const DofLayout& layout, LinearSolverSettings settings, MPI_Comm mpiComm)
    : impl_(std::make_unique<Impl>(layout, settings, mpiComm)) {
  const core::Stopwatch start;
  Impl& s = *impl_;
  s.comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpiComm));
  s.rank = s.comm->getRank();
  if (s.comm->getSize() != layout.ranks()) throw std::invalid_argument("linear system: the layout was made for another number of ranks");
  if (layout.modelNodeCount() != model.nodeCount()) throw std::invalid_argument("linear system: the layout was made for another model");
  s.scale = model.rotationScale();
  s.first = layout.firstRow(s.rank);
  s.end = layout.endRow(s.rank);
  s.rowMap = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(layout.equationCount()), static_cast<std::size_t>(s.end - s.first), 0, s.comm));

  // Graph, built once: an owned row couples to every equation of the elements it appears in.
  const auto ownedRows = static_cast<std::size_t>(s.end - s.first);
  std::vector<std::vector<GO>> nodeColumns(ownedRows / 6);  // per owned node (6 rows share the columns)
  for (std::size_t e = 0; e < model.elementCount(); ++e) {
    const std::vector<int> nodes = model.elementNodes(e);
    if (!layout.assembles(nodes, s.rank)) continue;
    s.local.push_back(e);
    if (layout.counts(nodes, s.rank)) s.counted.push_back(e);
    const std::vector<GO> t = s.targets(nodes);
    std::vector<GO> columnNodes;
    for (GO g : t) columnNodes.push_back(g / 6);
    std::sort(columnNodes.begin(), columnNodes.end());
    columnNodes.erase(std::unique(columnNodes.begin(), columnNodes.end()), columnNodes.end());
    for (GO rowNode : columnNodes)
      if (s.owns(6 * rowNode)) {
        auto& c = nodeColumns[static_cast<std::size_t>(rowNode - s.first / 6)];
        c.insert(c.end(), columnNodes.begin(), columnNodes.end());
      }
  }
  Teuchos::Array<std::size_t> entries(ownedRows);
  for (std::size_t k = 0; k < nodeColumns.size(); ++k) {
    auto& c = nodeColumns[k];
    c.push_back(s.first / 6 + static_cast<GO>(k));  // the diagonal, also for identity-only nodes
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    for (int d = 0; d < 6; ++d) entries[6 * k + static_cast<std::size_t>(d)] = 6 * c.size();
  }
  s.graph = Teuchos::rcp(new Graph(s.rowMap, entries()));
  for (std::size_t k = 0; k < nodeColumns.size(); ++k) {
    Teuchos::Array<GO> cols;
    for (GO q : nodeColumns[k])
      for (int d = 0; d < 6; ++d) cols.push_back(6 * q + d);
    for (int d = 0; d < 6; ++d) s.graph->insertGlobalIndices(s.first + static_cast<GO>(6 * k) + d, cols());
    std::vector<GO>().swap(nodeColumns[k]);
  }
  s.graph->fillComplete();
  // Fill-complete from the start (zeros), so that both matrices' values have the graph's final layout.
  s.matrix = Teuchos::rcp(new Matrix(s.graph));
  s.matrix->fillComplete();
  if (settings.choice == LinearSolverChoice::GmresCholesky) {
    s.preconditionerMatrix = Teuchos::rcp(new Matrix(s.graph));
    s.preconditionerMatrix->fillComplete();
  }
  if (s.choleskyPreconditioned()) s.setUpRootCopy();

  // Rigid-body modes in the scaled DOFs, for MueLu's smoothed aggregation.
  s.nullspace = Teuchos::rcp(new MultiVector(s.rowMap, 6));
  for (std::size_t p = 0; p < layout.nodeCount(); ++p) {
    const GO g = layout.row(static_cast<int>(p), 0);
    if (!s.owns(g)) continue;
    const Eigen::Vector3d& x = layout.positions()[p];
    for (int d = 0; d < 3; ++d) s.nullspace->replaceGlobalValue(g + d, d, 1.0);
    // Rotation about axis a: u = e_a x x, theta = e_a (scaled by the length).
    const double rot[3][3] = {{0, -x.z(), x.y()}, {x.z(), 0, -x.x()}, {-x.y(), x.x(), 0}};
    for (int a = 0; a < 3; ++a) {
      for (int d = 0; d < 3; ++d) s.nullspace->replaceGlobalValue(g + d, 3 + a, rot[d][a]);
      s.nullspace->replaceGlobalValue(g + 3 + a, 3 + a, s.scale);
    }
  }
  if (!isDirect(settings.choice)) {
    Stratimikos::DefaultLinearSolverBuilder builder;
    builder.setPreconditioningStrategyFactory(
        Teuchos::abstractFactoryStd<Thyra::PreconditionerFactoryBase<double>, Thyra::Ifpack2PreconditionerFactory<Matrix>>(),
        "Ifpack2");
    Stratimikos::enableMueLu<LO, GO, Map::node_type>(builder);
    builder.setParameterList(solverParameters(settings, s.nullspace));
    s.factory = builder.createLinearSolveStrategy("");
  }
  s.graphSeconds = start.seconds();
}

LinearSystem::~LinearSystem() = default;

// The CSR value position of every entry of an element whose equations are `targets` (the matrix
// is fill-complete: its local graph is final), or kSkip / kShift.
std::vector<long long> LinearSystem::Impl::entryOffsets(const Matrix& matrix, const std::vector<GO>& targets) const {
  const auto graph = matrix.getCrsGraph()->getLocalGraphHost();
  const auto colMap = matrix.getColMap();
  const std::size_t m = targets.size();
  std::vector<long long> offsets(m * m, kSkip);
  for (std::size_t i = 0; i < m; ++i) {
    const GO row = targets[i];
    if (!owns(row) || layout.isIdentityRow(row)) continue;
    const auto lrow = static_cast<std::size_t>(row - first);
    for (std::size_t j = 0; j < m; ++j) {
      const GO col = targets[j];
      if (layout.isIdentityRow(col)) {
        offsets[i * m + j] = kShift;
        continue;
      }
      offsets[i * m + j] = static_cast<long long>(csrPosition(graph, lrow, colMap->getLocalElement(col), "an element entry"));
    }
  }
  return offsets;
}

// Fills `matrix` from the model's element stiffnesses, with the prescribed DOFs eliminated
// (their coupling goes to `out.shift`) and the DOFs without stiffness and the local mechanisms held.
// The first assembly of a model sums its constant elements once and keeps the CSR positions of
// the other elements' entries; the elements at rest in the committed state are summed whenever
// that set changes (about once a step); every assembly then starts from that sum and adds the
// elements that are not at rest (and the change of those that left rest since the commit).
void LinearSystem::Impl::fill(Matrix& matrix, const StiffnessModel& model, Filled& out) {
  if (matrix.isFillComplete()) matrix.resumeFill();
  const auto values = matrix.getLocalValuesView();
  if (cachedModel != &model) {
    Kokkos::deep_copy(values, 0.0);
    constantShift.assign(static_cast<std::size_t>(end - first), 0.0);
    variableElements.clear();
    variableStart.assign(1, 0);
    variableOffsets.clear();
    variableTargets.clear();
    targetStart.assign(1, 0);
    for (std::size_t e : local) {
      const std::vector<GO> t = targets(model.elementNodes(e));
      const std::vector<long long> o = entryOffsets(matrix, t);
      if (model.elementIsConstant(e)) {
        addElement(values, t.data(), model.elementStiffness(e), o.data(), constantShift);
      } else {
        variableElements.push_back(e);
        variableOffsets.insert(variableOffsets.end(), o.begin(), o.end());
        variableStart.push_back(variableOffsets.size());
        variableTargets.insert(variableTargets.end(), t.begin(), t.end());
        targetStart.push_back(variableTargets.size());
      }
    }
    // Identity rows: 1 on the diagonal (no element writes to them). The graph is static and complete.
    const auto rowMapLocal = matrix.getRowMap();
    const auto colMapLocal = matrix.getColMap();
    const auto graph = matrix.getCrsGraph()->getLocalGraphHost();
    for (GO row = first; row < end; ++row) {
      if (!layout.isIdentityRow(row)) continue;
      const int lrow = rowMapLocal->getLocalElement(row), lcol = colMapLocal->getLocalElement(row);
      for (auto k = graph.row_map(lrow); k < graph.row_map(lrow + 1); ++k)
        if (graph.entries(k) == lcol) values(k) = 1.0;
    }
    constantValues.assign(values.data(), values.data() + values.extent(0));
    restSet.clear();
    cachedModel = &model;
  }
  if (static_cast<std::size_t>(values.extent(0)) != constantValues.size())
    throw std::logic_error("linear system: the matrix's storage changed");
  const std::size_t variables = variableElements.size();
  auto elementTargets = [&](std::size_t k) { return variableTargets.data() + targetStart[k]; };
  // (A rank whose elements are all constant has no variable ones, and its sum of the elements at
  // rest must still be made once: on 3 ranks the first rank's empty shift crashed the solve.)
  bool restCurrent = restSet.size() == variables && restShift.size() == constantShift.size() &&
                     restValues.size() == constantValues.size();
  for (std::size_t k = 0; k < variables && restCurrent; ++k)
    restCurrent = (restSet[k] != 0) == model.elementCommittedAtRest(variableElements[k]);
  if (!restCurrent) {
    restSet.resize(variables);
    std::copy(constantValues.begin(), constantValues.end(), values.data());
    restShift = constantShift;
    for (std::size_t k = 0; k < variables; ++k) {
      const std::size_t e = variableElements[k];
      restSet[k] = model.elementCommittedAtRest(e) ? 1 : 0;
      if (restSet[k]) addElement(values, elementTargets(k), model.elementRestStiffness(e), variableOffsets.data() + variableStart[k], restShift);
    }
    restValues.assign(values.data(), values.data() + values.extent(0));
  } else {
    std::copy(restValues.begin(), restValues.end(), values.data());
  }
  out.shift = restShift;
  for (std::size_t k = 0; k < variables; ++k) {
    const std::size_t e = variableElements[k];
    if (!restSet[k])
      addElement(values, elementTargets(k), model.elementStiffness(e), variableOffsets.data() + variableStart[k], out.shift);
    else if (!model.elementTrialAtRest(e))  // at rest when committed, no longer now: add the difference
      addElement(values, elementTargets(k), model.elementStiffness(e) - model.elementRestStiffness(e), variableOffsets.data() + variableStart[k],
                 out.shift);
  }
  matrix.fillComplete();
  holdUnstiffened(matrix, out);
}

// Holds the DOFs without stiffness and the local mechanisms of the filled matrix.
void LinearSystem::Impl::holdUnstiffened(Matrix& matrix, Filled& out) const {
  const Impl& s = *this;
  const DofLayout& layout = s.layout;
  // A zero diagonal is a DOF without stiffness (the spin of a zero-radius node whose contacts'
  // centroids lie on its axis): the matrix is positive semi-definite, so its row and column are
  // zero too; the DOF is held (diagonal 1, zero load). A non-finite one is an error, named.
  {
    Tpetra::Vector<double> diagonal(s.rowMap);
    matrix.getLocalDiagCopy(diagonal);
    const auto d = diagonal.getData(0);
    std::vector<GO> zero;
    long long bad = -1;
    for (std::size_t i = 0; i < d.size(); ++i) {
      if (!std::isfinite(d[i]) && bad < 0) bad = s.first + static_cast<long long>(i);
      if (d[i] == 0) zero.push_back(s.first + static_cast<GO>(i));
    }
    long long first = bad < 0 ? layout.equationCount() : bad;
    MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_LONG_LONG, MPI_MIN, s.mpiComm);
    if (first < layout.equationCount()) {
      int node = -1;
      for (std::size_t n = 0; n < layout.nodeCount() && node < 0; ++n)
        if (layout.row(static_cast<int>(n), 0) == 6 * (first / 6)) node = static_cast<int>(n);
      throw std::runtime_error("linear system: DOF " + std::to_string(first % 6) + " of node " + std::to_string(node) +
                               " has a non-finite stiffness");
    }
    long long zeros = static_cast<long long>(zero.size());
    MPI_Allreduce(MPI_IN_PLACE, &zeros, 1, MPI_LONG_LONG, MPI_SUM, s.mpiComm);
    out.heldDofs = zeros;
    if (zeros > 0) {
      matrix.resumeFill();
      for (GO row : zero) matrix.replaceGlobalValues(row, Teuchos::tuple<GO>(row), Teuchos::tuple<double>(1.0));
      matrix.fillComplete();
    }
    out.held.assign(zero.begin(), zero.end());
  }
  // A node whose own 6x6 block is singular can move in one combination of its DOFs without
  // straining any contact (a particle with too few, nearly aligned contacts: seen in a Da beam
  // with a 40 mm band). That mechanism makes the matrix singular and CG break down; it is held by
  // a spring of the block's stiffness along the null direction v (k v v^T added to the block).
  // The spring takes the loads along v, as a support takes its reaction: removeHeldMechanismLoads
  // removes them from the right-hand sides and from the out-of-balance.
  {
    std::vector<std::pair<GO, Eigen::Matrix<double, 6, 6>>> springs;
    std::vector<GO> cols;
    std::vector<double> vals;
    // The node blocks straight from the local CSR arrays (a row copy per row cost more than the check).
    const auto graph = matrix.getCrsGraph()->getLocalGraphHost();
    const auto values = matrix.getLocalMatrixHost().values;
    const auto colMap = matrix.getColMap();
    for (GO row0 = s.first; row0 < s.end; row0 += 6) {
      Eigen::Matrix<double, 6, 6> block = Eigen::Matrix<double, 6, 6>::Zero();
      bool free[6];
      double largest = 0;
      for (int d = 0; d < 6; ++d) {
        free[d] = !layout.isIdentityRow(row0 + d) &&
                  std::find(out.held.begin(), out.held.end(), row0 + d) == out.held.end();
        if (!free[d]) continue;
        const auto lrow = static_cast<std::size_t>(row0 + d - s.first);
        for (auto k = graph.row_map(lrow); k < graph.row_map(lrow + 1); ++k) {
          const GO c = colMap->getGlobalElement(graph.entries(k));
          if (c >= row0 && c < row0 + 6) block(d, c - row0) = values(k);
        }
        largest = std::max(largest, std::fabs(block(d, d)));
      }
      if (!(largest > 0)) continue;
      for (int d = 0; d < 6; ++d)
        if (!free[d]) {
          block.row(d).setZero();
          block.col(d).setZero();
          block(d, d) = largest;  // not part of the check
        }
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(0.5 * (block + block.transpose()));
      Eigen::Matrix<double, 6, 6> projector = Eigen::Matrix<double, 6, 6>::Zero();
      for (int k = 0; k < 6; ++k)
        if (eigen.eigenvalues()[k] < 1e-9 * largest) projector += eigen.eigenvectors().col(k) * eigen.eigenvectors().col(k).transpose();
      if (!projector.isZero(0.0)) {
        springs.emplace_back(row0, largest * projector);
        out.mechanismProjectors.emplace_back(row0, projector);
      }
    }
    long long count = static_cast<long long>(springs.size());
    MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG_LONG, MPI_SUM, s.mpiComm);
    out.mechanisms = count;
    if (count > 0) {
      matrix.resumeFill();
      for (const auto& [row0, spring] : springs)
        for (int d = 0; d < 6; ++d) {
          cols.clear();
          vals.clear();
          for (int e = 0; e < 6; ++e)
            if (spring(d, e) != 0) {
              cols.push_back(row0 + e);
              vals.push_back(spring(d, e));
            }
          if (!cols.empty())
            matrix.sumIntoGlobalValues(row0 + d, Teuchos::ArrayView<const GO>(cols), Teuchos::ArrayView<const double>(vals));
        }
      matrix.fillComplete();
    }
  }
}

void LinearSystem::Impl::factorPreconditioner() {
  const core::Stopwatch start;
  // Both matrices have the graph's pattern: one symbolic factorization serves either.
  const Matrix& source = preconditionerIsOperator ? *matrix : *preconditionerMatrix;
  if (!preconditionerFactors) {
    preconditionerFactors = std::make_unique<DirectSolver>(source, mpiComm, true, rootPattern, settings.verbose, true, singleFactors());
    const CholeskyFactorCost& cost = preconditionerFactors->factorCost();
    factorizationCost = settings.factorizationCost > 0
                            ? settings.factorizationCost
                            : factorizationCostEstimate(cost.flops, cost.entries, preconditionerFactors->matrixEntries(), layout.equationCount());
  } else {
    preconditionerFactors->refactor(source);
  }
  factorsCurrent = true;
  refactorNext = false;
  cycleIterations = 0;
  cycleColumns = 0;
  factorizationSeconds += start.seconds();
}

bool LinearSystem::Impl::factorsWornOut(int iterations, std::size_t columns) {
  const double perColumn = static_cast<double>(iterations) / static_cast<double>(columns);
  if (settings.factorReuse == LinearSolverSettings::FactorReuse::IterationLimit) return perColumn > settings.reuseFactors;
  cycleIterations += iterations;
  cycleColumns += static_cast<long long>(columns);
  return perColumn > (factorizationCost + cycleIterations) / static_cast<double>(cycleColumns);
}

template <class Krylov>
LinearSolveReport LinearSystem::Impl::solveWithReusedFactors(std::size_t columns, Krylov&& krylov) {
  LinearSolveReport report;
  const bool noReuse = settings.factorReuse == LinearSolverSettings::FactorReuse::IterationLimit && settings.reuseFactors == 0;
  if (!preconditionerFactors || (!factorsCurrent && (refactorNext || noReuse))) {
    factorPreconditioner();
    report.factorizations = 1;
  }
  if (!rootCurrent) copyOperatorToRoot();
  const LinearSolveReport first = krylov();
  report.iterations = first.iterations;
  report.converged = first.converged;
  int withCurrentFactors = first.iterations;
  if (!first.converged && !factorsCurrent) {
    // Factors of an earlier matrix were not good enough: those of this one.
    factorPreconditioner();
    lows = Teuchos::null;
    const LinearSolveReport again = krylov();
    report.iterations += again.iterations;
    report.converged = again.converged;
    report.factorizations += 1;
    withCurrentFactors = again.iterations;
  }
  // The iteration limit has always counted a failed attempt's iterations too; the cost rule
  // weighs the factors it judges by their own.
  const bool limitMode = settings.factorReuse == LinearSolverSettings::FactorReuse::IterationLimit;
  refactorNext = !report.converged || factorsWornOut(limitMode ? report.iterations : withCurrentFactors, columns);
  return report;
}

void LinearSystem::Impl::setUpRootCopy() {
  rootPattern = std::make_shared<const GatheredPattern>(*matrix, mpiComm);
  if (rank != 0) return;
  const std::size_t n = static_cast<std::size_t>(layout.equationCount());
  rootMap = Teuchos::rcp(new Map(static_cast<Tpetra::global_size_t>(n), 0, Teuchos::rcp(new Teuchos::MpiComm<int>(MPI_COMM_SELF))));
  const auto& start = rootPattern->rowStart();
  Teuchos::Array<std::size_t> lengths(n);
  for (std::size_t r = 0; r < n; ++r) lengths[r] = start[r + 1] - start[r];
  // On a fill-complete graph, so that refilling the values (resumeFill, fillComplete) is cheap.
  auto rootGraph = Teuchos::rcp(new Graph(rootMap, lengths()));
  for (std::size_t r = 0; r < n; ++r) {
    const Teuchos::Array<GO> cols(rootPattern->columns().begin() + static_cast<std::ptrdiff_t>(start[r]),
                                  rootPattern->columns().begin() + static_cast<std::ptrdiff_t>(start[r + 1]));
    rootGraph->insertGlobalIndices(static_cast<GO>(r), cols());
  }
  rootGraph->fillComplete();
  rootMatrix = Teuchos::rcp(new Matrix(rootGraph));
  rootMatrix->fillComplete();
  // Where each gathered entry lives in the CSR values, found once: copying by global indices
  // (replaceGlobalValues) searched every entry's column again on each assembly, 13 % of a Hoover Ba
  // run's time.
  const auto graph = rootMatrix->getCrsGraph()->getLocalGraphHost();
  const auto colMap = rootMatrix->getColMap();
  rootPositions.resize(start.back());
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t j = start[r]; j < start[r + 1]; ++j)
      rootPositions[j] = csrPosition(graph, r, colMap->getLocalElement(static_cast<GO>(rootPattern->columns()[j])),
                                     "a gathered entry (root copy)");
}

void LinearSystem::Impl::copyOperatorToRoot() {
  const std::vector<double> values = rootPattern->values(*matrix);  // collective
  rootCurrent = true;
  if (rank != 0) return;
  rootMatrix->resumeFill();
  if (values.size() != rootPositions.size()) throw std::logic_error("linear system: the gathered values do not fit the root copy");
  const auto target = rootMatrix->getLocalValuesView();
  for (std::size_t j = 0; j < rootPositions.size(); ++j) target(rootPositions[j]) = values[j];
  rootMatrix->fillComplete();
}

LinearSolveReport LinearSystem::Impl::rootKrylovSolve(const std::vector<double>& b, std::vector<double>& x, std::size_t k,
                                                       const std::vector<double>& columnTolerances) {
  const core::Stopwatch start;
  const std::size_t n = static_cast<std::size_t>(layout.equationCount());
  LinearSolveReport report;
  int outcome[2] = {0, 0};  // iterations, converged
  onRootForAll(mpiComm, [&] {
    if (lows.is_null()) setUpPreconditionedSolver();
    MultiVector rootB(rootMap, k), rootX(rootMap, k);
    for (std::size_t c = 0; c < k; ++c) {
      auto bc = rootB.getDataNonConst(c);
      auto xc = rootX.getDataNonConst(c);
      for (std::size_t i = 0; i < n; ++i) {
        bc[i] = b[c * n + i];
        xc[i] = x[c * n + i];
      }
    }
    report = krylovSolve(rootB, rootX, columnTolerances);
    for (std::size_t c = 0; c < k; ++c) {
      const auto xc = rootX.getData(c);
      std::copy(xc.begin(), xc.end(), x.begin() + static_cast<std::ptrdiff_t>(c * n));
    }
    outcome[0] = report.iterations;
    outcome[1] = report.converged ? 1 : 0;
  });
  MPI_Bcast(outcome, 2, MPI_INT, 0, mpiComm);
  MPI_Bcast(x.data(), static_cast<int>(x.size()), MPI_DOUBLE, 0, mpiComm);
  report.iterations = outcome[0];
  report.converged = outcome[1] != 0;
  krylovSeconds += start.seconds();
  krylovIterations += report.iterations;
  return report;
}

void LinearSystem::Impl::setUpPreconditionedSolver() {
  preconditioner = Teuchos::rcp(new FactorsAsOperator(rootMap, *preconditionerFactors));  // rank 0
  auto op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double>>(rootMatrix));
  auto precOp = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double>>(preconditioner));
  lows = factory->createOp();
  Thyra::initializePreconditionedOp<double>(*factory, op, Thyra::rightPrec<double>(precOp), lows.ptr());
}

LinearSolveReport LinearSystem::Impl::krylovSolve(const MultiVector& rhs, MultiVector& x,
                                                   const std::vector<double>& columnTolerances) const {
  // One column at a time: Ifpack2's Gauss-Seidel is several times slower per column on a
  // multi-vector here than on single vectors.
  LinearSolveReport report;
  report.converged = true;
  for (std::size_t c = 0; c < rhs.getNumVectors(); ++c) {
    auto thyraX = Thyra::createVector(x.getVectorNonConst(c));
    auto thyraB = Thyra::createConstVector(rhs.getVector(c));
    Thyra::SolveStatus<double> status;
    if (c < columnTolerances.size() && columnTolerances[c] > settings.tolerance) {
      // ||r|| / ||b||, as the parameter list's own tolerance is measured.
      const Thyra::SolveCriteria<double> looser(Thyra::SolveMeasureType(Thyra::SOLVE_MEASURE_NORM_RESIDUAL, Thyra::SOLVE_MEASURE_NORM_RHS),
                                                columnTolerances[c]);
      status = lows->solve(Thyra::NOTRANS, *thyraB, thyraX.ptr(), Teuchos::ptrFromRef(looser));
    } else {
      status = lows->solve(Thyra::NOTRANS, *thyraB, thyraX.ptr());
    }
    report.converged = report.converged && status.solveStatus == Thyra::SOLVE_STATUS_CONVERGED;
    if (!status.extraParameters.is_null() && status.extraParameters->isParameter("Belos/Iteration Count"))
      report.iterations += status.extraParameters->get<int>("Belos/Iteration Count");
  }
  return report;
}

void LinearSystem::assemble(const StiffnessModel& model) {
  const core::Stopwatch start;
  Impl& s = *impl_;
  Impl::Filled filled;
  s.fill(*s.matrix, model, filled);
  s.shift = std::move(filled.shift);
  s.held = std::move(filled.held);
  s.heldDofs = filled.heldDofs;
  s.mechanisms = filled.mechanisms;
  s.mechanismProjectors = gatherProjectors(filled.mechanismProjectors, s.mpiComm);
  s.preconditionerIsOperator = !s.preconditionerFresh;
  s.preconditionerFresh = false;
  s.factorsCurrent = false;
  s.rootCurrent = false;
  s.assembled = true;
  s.lows = Teuchos::null;
  s.assemblySeconds = start.seconds();
}

void LinearSystem::assemblePreconditioner(const StiffnessModel& model) {
  Impl& s = *impl_;
  if (!takesPreconditioner()) return;
  Impl::Filled unused;
  s.fill(*s.preconditionerMatrix, model, unused);
  s.preconditionerFresh = true;
}

LinearSolveReport LinearSystem::solve(const std::vector<Eigen::VectorXd>& loads, const std::vector<double>& factors,
                                      std::vector<Eigen::VectorXd>& solutions, const std::vector<double>& columnTolerances) {
  Impl& s = *impl_;
  if (!s.assembled) throw std::logic_error("linear system: solve before assemble");
  if (loads.size() != factors.size() || loads.empty()) throw std::invalid_argument("linear system: one prescribed factor per load");
  if (!columnTolerances.empty() && columnTolerances.size() != loads.size())
    throw std::invalid_argument("linear system: one column tolerance per load, or none");
  const core::Stopwatch start;
  const DofLayout& layout = s.layout;
  const std::size_t k = loads.size();
  auto rhs = Teuchos::rcp(new MultiVector(s.rowMap, k));
  auto x = Teuchos::rcp(new MultiVector(s.rowMap, k));
  const bool guess = solutions.size() == k;
  for (std::size_t c = 0; c < k && guess; ++c) {
    auto xc = x->getDataNonConst(c);
    const auto b = rhs->getData(c);
    for (std::size_t node = 0; node < layout.nodeCount(); ++node) {
      if (!s.owns(layout.row(static_cast<int>(node), 0))) continue;
      for (int d = 0; d < 6; ++d) {
        const GO row = layout.row(static_cast<int>(node), d);
        const auto i = static_cast<std::size_t>(row - s.first);
        xc[i] = layout.isIdentityRow(row) ? b[i] : solutions[c][static_cast<Eigen::Index>(6 * node + static_cast<std::size_t>(d))] * s.scaleOf(row);
      }
    }
  }
  for (std::size_t c = 0; c < k; ++c) s.rightHandSide(loads[c], factors[c], *rhs, c);
  LinearSolveReport report;
  std::vector<double> replicated;  // the solutions, n per column, when the solve left them on every rank
  if (isDirect(s.settings.choice)) {
    const core::Stopwatch factorStart;
    if (!s.direct)
      s.direct = std::make_unique<DirectSolver>(*s.matrix, s.mpiComm, s.settings.choice == LinearSolverChoice::DirectCholesky, nullptr,
                                              s.settings.verbose);
    else if (!s.factorsCurrent)
      s.direct->refactor(*s.matrix);
    s.factorizationSeconds += factorStart.seconds();
    s.direct->solve(*rhs, replicated);
    report.converged = true;
    report.factorizations = s.factorsCurrent ? 0 : 1;
    s.factorsCurrent = true;
  } else if (s.choleskyPreconditioned()) {
    const std::size_t n = static_cast<std::size_t>(layout.equationCount());
    const RankOrderGather gather(static_cast<int>(s.end - s.first), s.mpiComm);
    std::vector<double> b(n * k), rootX(n * k);
    for (std::size_t c = 0; c < k; ++c) {
      gather.toRoot(rhs->getData(c).getRawPtr(), b.data() + c * n);
      gather.toRoot(x->getData(c).getRawPtr(), rootX.data() + c * n);
    }
    // A retry with fresh factors goes on from where the failed attempt got.
    report = s.solveWithReusedFactors(k, [&] { return s.rootKrylovSolve(b, rootX, k, columnTolerances); });
    replicated = std::move(rootX);
  } else {
    if (s.lows.is_null()) {
      // MueLu estimates the largest eigenvalue for the prolongator damping by power iterations from
      // a random vector, which Tpetra seeds from std::rand(): reseed so that every set-up is the
      // same whatever came before.
      std::srand(20150101u);
      auto op = Thyra::createConstLinearOp(Teuchos::rcp_implicit_cast<const Tpetra::Operator<double>>(s.matrix));
      s.lows = Thyra::linearOpWithSolve(*s.factory, op);
    }
    const core::Stopwatch krylovStart;
    const LinearSolveReport krylov = s.krylovSolve(*rhs, *x, columnTolerances);
    s.krylovSeconds += krylovStart.seconds();
    s.krylovIterations += krylov.iterations;
    report.iterations = krylov.iterations;
    report.converged = krylov.converged;
  }
  s.factorizations += report.factorizations;
  // Gather every column to every rank, back in system order with unscaled rotations.
  const RankOrderGather gather(static_cast<int>(s.end - s.first), s.mpiComm);
  solutions.resize(k);
  const auto n = static_cast<std::size_t>(layout.equationCount());
  std::vector<double> all(n);
  for (std::size_t c = 0; c < k; ++c) {
    if (replicated.empty())
      gather(x->getData(c).getRawPtr(), all.data());
    else
      std::copy(replicated.begin() + static_cast<std::ptrdiff_t>(c * n), replicated.begin() + static_cast<std::ptrdiff_t>((c + 1) * n), all.data());
    solutions[c] = s.toSystemVector(all.data());
  }
  report.seconds = start.seconds();
  return report;
}

const std::vector<std::size_t>& LinearSystem::localElements() const { return impl_->local; }
const std::vector<std::size_t>& LinearSystem::countedElements() const { return impl_->counted; }
const DofLayout& LinearSystem::layout() const { return impl_->layout; }
double LinearSystem::assemblySeconds() const { return impl_->assemblySeconds; }
double LinearSystem::graphSeconds() const { return impl_->graphSeconds; }
long long LinearSystem::heldDofs() const { return impl_->heldDofs; }
long long LinearSystem::heldMechanisms() const { return impl_->mechanisms; }

void LinearSystem::removeHeldMechanismLoads(Eigen::VectorXd& equations) const { impl_->removeHeldMechanismLoads(equations); }

void LinearSystem::Impl::removeHeldMechanismLoads(Eigen::VectorXd& equations) const {
  for (const auto& [row0, projector] : mechanismProjectors) {
    Eigen::Matrix<double, 6, 1> scaled;
    for (int d = 0; d < 6; ++d) scaled[d] = equations[row0 + d] / scaleOf(row0 + d);  // as the right-hand side
    scaled -= projector * scaled;
    for (int d = 0; d < 6; ++d) equations[row0 + d] = scaled[d] * scaleOf(row0 + d);
  }
}

void LinearSystem::Impl::rightHandSide(const Eigen::VectorXd& load, double factor, MultiVector& rhs, std::size_t column) const {
  Eigen::VectorXd eq = layout.toEquations(load);
  removeHeldMechanismLoads(eq);  // the springs would only turn them into motion along the mechanism
  auto b = rhs.getDataNonConst(column);
  for (GO row = first; row < end; ++row) {
    const auto i = static_cast<std::size_t>(row - first);
    b[i] = layout.isIdentityRow(row) ? factor * layout.prescribedValue(row) * scaleOf(row) : eq[row] / scaleOf(row) - factor * shift[i];
  }
  for (GO row : held) rhs.replaceGlobalValue(row, column, 0.0);
}

Eigen::VectorXd LinearSystem::Impl::toSystemVector(const double* scaledEquations) const {
  Eigen::VectorXd all(layout.equationCount());
  for (Eigen::Index i = 0; i < all.size(); ++i) all[i] = scaledEquations[i] / scaleOf(i);
  return layout.toSystem(all);
}

bool LinearSystem::solvesBordered() const {
  // With CG+Cholesky too: the bordered matrix is not symmetric, so its solve is GMRES either way.
  return impl_->choleskyPreconditioned() && impl_->settings.borderedSolve == LinearSolverSettings::BorderedSolve::Augmented;
}

LinearSolveReport LinearSystem::solveBordered(const Eigen::VectorXd& f, const Eigen::VectorXd& r, const LinearFunctional& c, double cl,
                                              double scale, double rho, double tolerance, Eigen::VectorXd& dq, double& dl,
                                              Eigen::VectorXd& aF) {
  Impl& s = *impl_;
  if (!s.assembled) throw std::logic_error("linear system: solve before assemble");
  if (!solvesBordered())
    throw std::logic_error("linear system: the bordered solve needs CG+Cholesky or GMRES+Cholesky with BorderedSolve::Augmented");
  const core::Stopwatch start;
  const DofLayout& layout = s.layout;
  const auto n = static_cast<std::size_t>(layout.equationCount());
  MultiVector rhs(s.rowMap, 2);
  s.rightHandSide(f, 0.0, rhs, 0);
  s.rightHandSide(r, 0.0, rhs, 1);
  const RankOrderGather gather(static_cast<int>(s.end - s.first), s.mpiComm);
  BorderedKrylovProblem problem;
  problem.f.resize(n);
  problem.r.resize(n);
  gather.toRoot(rhs.getData(0).getRawPtr(), problem.f.data());
  gather.toRoot(rhs.getData(1).getRawPtr(), problem.r.data());
  // c . q = c . T (x / scale): the functional on the scaled equations, 0 on the prescribed rows (the
  // held rows are decoupled with a zero right-hand side: dq is 0 there).
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(layout.nodeCount() * 6));
  for (const auto& [i, v] : c.terms) coefficients[i] += v;
  const Eigen::VectorXd onEquations = layout.toEquations(coefficients);
  problem.c.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i)
    if (!layout.isIdentityRow(static_cast<long long>(i))) problem.c[i] = onEquations[static_cast<Eigen::Index>(i)] / s.scaleOf(static_cast<long long>(i));
  problem.cl = cl;
  problem.s = scale;
  problem.rho = rho;
  problem.tolerance = std::max(tolerance, s.settings.tolerance);
  problem.maxIterations = s.settings.maxIterations;
  problem.flexible = s.singleFactors();

  BorderedKrylovResult result;
  // A retry with fresh factors starts from zero again.
  LinearSolveReport report = s.solveWithReusedFactors(1, [&] {
    const core::Stopwatch krylovStart;
    int outcome[2] = {0, 0};
    onRootForAll(s.mpiComm, [&] {
      problem.k = s.rootMatrix;
      problem.factors = s.preconditionerFactors.get();
      result = solveBorderedOnRoot(problem);
      outcome[0] = result.iterations;
      outcome[1] = result.converged ? 1 : 0;
    });
    MPI_Bcast(outcome, 2, MPI_INT, 0, s.mpiComm);
    result.iterations = outcome[0];
    result.converged = outcome[1] != 0;
    result.dq.resize(n);
    result.aF.resize(n);
    MPI_Bcast(result.dq.data(), static_cast<int>(n), MPI_DOUBLE, 0, s.mpiComm);
    MPI_Bcast(result.aF.data(), static_cast<int>(n), MPI_DOUBLE, 0, s.mpiComm);
    MPI_Bcast(&result.dl, 1, MPI_DOUBLE, 0, s.mpiComm);
    s.krylovSeconds += krylovStart.seconds();
    s.krylovIterations += result.iterations;
    LinearSolveReport attempt;
    attempt.iterations = result.iterations;
    attempt.converged = result.converged;
    return attempt;
  });
  s.factorizations += report.factorizations;
  dq = s.toSystemVector(result.dq.data());
  aF = s.toSystemVector(result.aF.data());
  dl = result.dl;
  report.seconds = start.seconds();
  return report;
}
void LinearSystem::renewFactors() {
  impl_->factorsCurrent = false;
  impl_->refactorNext = true;
}

LinearSystem::ReusedFactors LinearSystem::reusedFactors() const {
  const Impl& s = *impl_;
  ReusedFactors f;
  if (!s.choleskyPreconditioned() || !s.preconditionerFactors) return f;
  f.present = true;
  f.values = s.preconditionerFactors->factoredValues();
  f.refactorNext = s.refactorNext;
  f.cycleIterations = s.cycleIterations;
  f.cycleColumns = s.cycleColumns;
  return f;
}

void LinearSystem::restoreReusedFactors(const ReusedFactors& f) {
  Impl& s = *impl_;
  if (!f.present || !s.choleskyPreconditioned()) return;
  const core::Stopwatch start;
  s.preconditionerFactors = std::make_unique<DirectSolver>(*s.matrix, s.mpiComm, s.rootPattern, f.values, s.settings.verbose, s.singleFactors());
  const CholeskyFactorCost& cost = s.preconditionerFactors->factorCost();
  s.factorizationCost = s.settings.factorizationCost > 0
                            ? s.settings.factorizationCost
                            : factorizationCostEstimate(cost.flops, cost.entries, s.preconditionerFactors->matrixEntries(), s.layout.equationCount());
  s.factorsCurrent = false;  // they factorize an earlier matrix
  s.refactorNext = f.refactorNext;
  s.cycleIterations = f.cycleIterations;
  s.cycleColumns = f.cycleColumns;
  s.lows = Teuchos::null;
  s.factorizationSeconds += start.seconds();
}
long long LinearSystem::factorizations() const { return impl_->factorizations; }
double LinearSystem::factorizationSeconds() const { return impl_->factorizationSeconds; }
double LinearSystem::krylovSeconds() const { return impl_->krylovSeconds; }
long long LinearSystem::krylovIterations() const { return impl_->krylovIterations; }
double LinearSystem::factorizationCost() const { return impl_->factorizationCost; }

double factorizationCostEstimate(double factorFlops, long long factorEntries, long long matrixEntries, long long rows) {
  // Per iteration: forward and backward substitution (2 flops per factor entry each), the
  // product with the matrix, and ~10 vector operations (CG; GMRES's orthogonalization grows with
  // its iteration count, ~10 iterations here).
  const double iterationFlops = 4.0 * static_cast<double>(factorEntries) + 2.0 * static_cast<double>(matrixEntries) + 20.0 * static_cast<double>(rows);
  return factorFlops / iterationFlops / kFactorizationFlopRateOverSolves;
}
bool LinearSystem::takesPreconditioner() const { return impl_->settings.choice == LinearSolverChoice::GmresCholesky; }

}  // namespace mesofrac::coupling
