// LinearSystem's treatment of a local mechanism: a node whose own 6x6 block is singular (here a
// spring to a fixed node that resists every motion but one combination v of translation and
// rotation) is held along v by a spring of the block's stiffness; every other direction keeps its
// exact stiffness. Without that, the matrix is singular and CG cannot solve a load along v.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>

#include "mesofrac/coupling/linear_system.hpp"

using namespace mesofrac::coupling;

namespace {

Eigen::Matrix<double, 6, 1> mechanismDirection() {
  Eigen::Matrix<double, 6, 1> v;
  v << 0.3, -0.5, 0.2, 0.6, 0.1, -0.5;  // translation and rotation mixed
  return v.normalized();
}

// A line of nodes along x: node 0 fixed, each other node tied to node 0 by k (I - v v^T) with a
// different k (so the rows differ), i.e. every free node has the mechanism v.
class SpringModel : public StiffnessModel {
 public:
  SpringModel(int nodes, double factor) : factor_(factor) {
    for (int i = 0; i < nodes; ++i) positions_.emplace_back(0.01 * i, 0, 0);
  }
  std::size_t nodeCount() const override { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return positions_; }
  std::size_t elementCount() const override { return positions_.size() - 1; }
  std::vector<int> elementNodes(std::size_t e) const override { return {0, static_cast<int>(e + 1)}; }
  Eigen::MatrixXd elementStiffness(std::size_t e) const override {
    const Eigen::Matrix<double, 6, 1> v = mechanismDirection();
    const Eigen::Matrix<double, 6, 6> s = factor_ * stiffness(e) * (Eigen::Matrix<double, 6, 6>::Identity() - v * v.transpose());
    Eigen::MatrixXd k(12, 12);
    k << s, -s, -s, s;
    return k;
  }
  double rotationScale() const override { return 1.0; }
  std::vector<double> nodeVolumes() const override { return std::vector<double>(positions_.size(), 1.0); }
  static double stiffness(std::size_t e) { return 1e8 * (1.0 + 0.1 * static_cast<double>(e)); }

 private:
  double factor_;
  std::vector<Eigen::Vector3d> positions_;
};

// The same system refilled with the stiffness times `factors[i]` and solved again each time (the
// direct solver refactorizes, the iterative one sets up its preconditioner again).
void expectHeldMechanism(LinearSolverChoice choice, const std::vector<double>& factors) {
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const int nodes = 9;
  const SpringModel shape(nodes, 1.0);
  std::vector<PrescribedDof> fixed;
  for (int d = 0; d < 6; ++d) fixed.push_back({0, d, 0.0});
  const DofLayout layout(shape, fixed, {}, ranks);
  LinearSystem system(shape, layout, LinearSolverSettings{choice, 1e-12, 500}, MPI_COMM_WORLD);
  for (double factor : factors) {
    const SpringModel model(nodes, factor);
    system.assemble(model);
    EXPECT_EQ(system.heldMechanisms(), nodes - 1);
    EXPECT_EQ(system.heldDofs(), 0);

    // A load on every free node with a part along v and a part across it.
    const Eigen::Matrix<double, 6, 1> v = mechanismDirection();
    Eigen::Matrix<double, 6, 1> w;
    w << 1, 0, 0, 0, 0, 0;
    w -= v * v.dot(w);
    Eigen::VectorXd load = Eigen::VectorXd::Zero(layout.equationCount());
    for (int n = 1; n < nodes; ++n) load.segment<6>(6 * n) = 2.0 * v + 3.0 * w;
    std::vector<Eigen::VectorXd> solutions;
    const LinearSolveReport report = system.solve({load}, {0.0}, solutions);
    ASSERT_TRUE(report.converged);
    for (int n = 1; n < nodes; ++n) {
      const Eigen::Matrix<double, 6, 1> u = solutions[0].segment<6>(6 * n);
      const double k = factor * SpringModel::stiffness(static_cast<std::size_t>(n - 1));
      // Across v: the exact compliance 1/k; along v: the holding spring (the block's largest
      // diagonal, k (1 - min v_d^2)).
      EXPECT_NEAR((u - v * v.dot(u)).dot(w) / w.squaredNorm(), 3.0 / k, 1e-9 / k) << "node " << n << ", factor " << factor;
      const double largest = k * (1 - v.cwiseAbs2().minCoeff());
      EXPECT_NEAR(v.dot(u), 2.0 / largest, 1e-9 / k) << "node " << n << ", factor " << factor;
    }
  }
}

}  // namespace

TEST(LinearSystem, LocalMechanismIsHeldAlongItsNullDirectionOnly) {
  expectHeldMechanism(LinearSolverChoice::CgIfpack2, {1.0, 3.0});
}

TEST(LinearSystem, CholeskyRefactorizesNewValuesOnTheSamePattern) {
  expectHeldMechanism(LinearSolverChoice::DirectCholesky, {1.0, 3.0, 0.5});
  expectHeldMechanism(LinearSolverChoice::GmresCholesky, {1.0, 3.0, 0.5});  // preconditioned by its own factors
}
