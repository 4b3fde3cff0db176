// LinearSystem's treatment of a local mechanism: a node whose own 6x6 block is singular (here a
// spring to a fixed node that resists every motion but one combination v of translation and
// rotation) is held along v by a spring of the block's stiffness; every other direction keeps its
// exact stiffness. Without that, the matrix is singular and CG cannot solve a load along v.
// The same systems check that the Cholesky-based solvers refactorize new values, and when CG
// keeps the factors of an earlier assembly and when it takes new ones.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <memory>

#include "mesofrac/coupling/linear_system.hpp"
#include "tiny_beam.hpp"

using namespace mesofrac::coupling;

namespace {

Eigen::Matrix<double, 6, 1> mechanismDirection() {
  Eigen::Matrix<double, 6, 1> v;
  v << 0.3, -0.5, 0.2, 0.6, 0.1, -0.5;  // translation and rotation mixed
  return v.normalized();
}

// A line of nodes along x: node 0 fixed, each other node n tied to node 0 by k (I - v v^T) with a
// different k (so the rows differ) times the factor of element n - 1, i.e. every free node has the
// mechanism v.
class SpringModel : public StiffnessModel {
 public:
  SpringModel(int nodes, double factor) : SpringModel(std::vector<double>(static_cast<std::size_t>(nodes - 1), factor)) {}
  explicit SpringModel(std::vector<double> elementFactors) : factors_(std::move(elementFactors)) {
    for (std::size_t i = 0; i <= factors_.size(); ++i) positions_.emplace_back(0.01 * static_cast<double>(i), 0, 0);
  }
  std::size_t nodeCount() const override { return positions_.size(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return positions_; }
  std::size_t elementCount() const override { return positions_.size() - 1; }
  std::vector<int> elementNodes(std::size_t e) const override { return {0, static_cast<int>(e + 1)}; }
  Eigen::MatrixXd elementStiffness(std::size_t e) const override {
    const Eigen::Matrix<double, 6, 1> v = mechanismDirection();
    const Eigen::Matrix<double, 6, 6> s = factors_[e] * stiffness(e) * (Eigen::Matrix<double, 6, 6>::Identity() - v * v.transpose());
    Eigen::MatrixXd k(12, 12);
    k << s, -s, -s, s;
    return k;
  }
  double rotationScale() const override { return 1.0; }
  std::vector<double> nodeVolumes() const override { return std::vector<double>(positions_.size(), 1.0); }
  static double stiffness(std::size_t e) { return 1e8 * (1.0 + 0.1 * static_cast<double>(e)); }

 private:
  std::vector<double> factors_;
  std::vector<Eigen::Vector3d> positions_;
};

// The same springs softening from a rest state (factor 1) with their committed and trial factors
// apart, as a fracture model's contacts damage: the linear system keeps the sum of the springs at
// rest in the committed state and adds the others (and the change of those softened since).
class SofteningSprings : public StiffnessModel {
 public:
  explicit SofteningSprings(int nodes)
      : committed(static_cast<std::size_t>(nodes - 1), 1.0), trial(committed), rest_(nodes, 1.0) {}
  std::size_t nodeCount() const override { return rest_.nodeCount(); }
  const std::vector<Eigen::Vector3d>& nodePositions() const override { return rest_.nodePositions(); }
  std::size_t elementCount() const override { return rest_.elementCount(); }
  std::vector<int> elementNodes(std::size_t e) const override { return rest_.elementNodes(e); }
  Eigen::MatrixXd elementStiffness(std::size_t e) const override { return trial[e] * rest_.elementStiffness(e); }
  bool elementCommittedAtRest(std::size_t e) const override { return committed[e] == 1.0; }
  bool elementTrialAtRest(std::size_t e) const override { return trial[e] == 1.0; }
  Eigen::MatrixXd elementRestStiffness(std::size_t e) const override { return rest_.elementStiffness(e); }
  double rotationScale() const override { return 1.0; }
  std::vector<double> nodeVolumes() const override { return rest_.nodeVolumes(); }
  std::vector<double> committed, trial;

 private:
  SpringModel rest_;
};

// The direction across v that the test loads use.
Eigen::Matrix<double, 6, 1> acrossDirection() {
  const Eigen::Matrix<double, 6, 1> v = mechanismDirection();
  Eigen::Matrix<double, 6, 1> w;
  w << 1, 0, 0, 0, 0, 0;
  return w - v * v.dot(w);
}

// A load on every free node with a part along v and a part across it.
Eigen::VectorXd mixedLoad(const DofLayout& layout, int nodes) {
  Eigen::VectorXd load = Eigen::VectorXd::Zero(layout.equationCount());
  for (int n = 1; n < nodes; ++n) load.segment<6>(6 * n) = 2.0 * mechanismDirection() + 3.0 * acrossDirection();
  return load;
}

// Assembles `model`, whose element factors are `elementFactors`, and checks the solution of mixedLoad.
LinearSolveReport expectSolutionOf(LinearSystem& system, const DofLayout& layout, const StiffnessModel& model,
                                   const std::vector<double>& elementFactors) {
  system.assemble(model);
  const int nodes = static_cast<int>(elementFactors.size()) + 1;
  EXPECT_EQ(system.heldMechanisms(), nodes - 1);
  EXPECT_EQ(system.heldDofs(), 0);
  const Eigen::Matrix<double, 6, 1> v = mechanismDirection(), w = acrossDirection();
  const Eigen::VectorXd load = mixedLoad(layout, nodes);
  std::vector<Eigen::VectorXd> solutions;
  const LinearSolveReport report = system.solve({load}, {0.0}, solutions);
  EXPECT_TRUE(report.converged);
  for (int n = 1; n < nodes && report.converged; ++n) {
    const Eigen::Matrix<double, 6, 1> u = solutions[0].segment<6>(6 * n);
    const double factor = elementFactors[static_cast<std::size_t>(n - 1)];
    const double k = factor * SpringModel::stiffness(static_cast<std::size_t>(n - 1));
    // Across v: the exact compliance 1/k; along v: no motion, the holding spring takes the load
    // along the mechanism as a support would (before, the spring turned it into a motion of
    // 2 / (k (1 - min v_d^2)), the block's largest diagonal).
    EXPECT_NEAR((u - v * v.dot(u)).dot(w) / w.squaredNorm(), 3.0 / k, 1e-9 / k) << "node " << n << ", factor " << factor;
    EXPECT_NEAR(v.dot(u), 0.0, 1e-9 / k) << "node " << n << ", factor " << factor;
  }
  return report;
}

LinearSolveReport expectExactSolution(LinearSystem& system, const DofLayout& layout, const std::vector<double>& elementFactors) {
  return expectSolutionOf(system, layout, SpringModel(elementFactors), elementFactors);
}

struct SpringSystem {
  static constexpr int nodes = 9;
  std::unique_ptr<DofLayout> layout;
  std::unique_ptr<LinearSystem> system;
  explicit SpringSystem(LinearSolverSettings settings) {
    int ranks = 1;
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
    const SpringModel shape(nodes, 1.0);
    std::vector<PrescribedDof> fixed;
    for (int d = 0; d < 6; ++d) fixed.push_back({0, d, 0.0});
    layout = std::make_unique<DofLayout>(shape, fixed, std::vector<RigidMaster>{}, ranks);
    system = std::make_unique<LinearSystem>(shape, *layout, settings, MPI_COMM_WORLD);
  }
  LinearSolveReport expectExact(const std::vector<double>& elementFactors) { return expectExactSolution(*system, *layout, elementFactors); }
};

// The same system refilled with the stiffness times `factors[i]` and solved again each time (the
// direct solver refactorizes, the iterative one sets up its preconditioner again).
void expectHeldMechanism(LinearSolverChoice choice, const std::vector<double>& factors,
                         LinearSolverSettings::FactorPrecision precision = LinearSolverSettings::FactorPrecision::Double) {
  LinearSolverSettings settings = test::iterationLimitSettings(choice, 1e-12, 500);
  settings.factorPrecision = precision;
  SpringSystem s(settings);
  for (double factor : factors) s.expectExact(std::vector<double>(SpringSystem::nodes - 1, factor));
}

// Every element softened by its own factor: 8 distinct eigenvalues of the system preconditioned
// by the factors of the undamaged one, so CG needs about 8 iterations with them.
std::vector<double> distinctFactors(double shift) {
  std::vector<double> f;
  for (int e = 0; e + 1 < SpringSystem::nodes; ++e) f.push_back(1.0 / (1.0 + e + shift));
  return f;
}

}  // namespace

TEST(LinearSystem, LocalMechanismIsHeldAlongItsNullDirectionOnly) {
  expectHeldMechanism(LinearSolverChoice::CgIfpack2, {1.0, 3.0});
}

TEST(LinearSystem, CholeskyRefactorizesNewValuesOnTheSamePattern) {
  expectHeldMechanism(LinearSolverChoice::DirectCholesky, {1.0, 3.0, 0.5});
  expectHeldMechanism(LinearSolverChoice::GmresCholesky, {1.0, 3.0, 0.5});  // preconditioned by its own factors
}

TEST(LinearSystem, AssemblyKeepsTheSumAtRestAndAddsTheSpringsThatLeftIt) {
  SpringSystem s(test::iterationLimitSettings(LinearSolverChoice::DirectCholesky, 1e-12, 500));
  SofteningSprings model(SpringSystem::nodes);
  expectSolutionOf(*s.system, *s.layout, model, model.trial);  // all at rest
  model.trial[3] = 0.5;  // softened since the commit: at rest when committed, no longer now
  model.trial[5] = 0.25;
  expectSolutionOf(*s.system, *s.layout, model, model.trial);
  model.committed = model.trial;  // committed: the set at rest changes
  expectSolutionOf(*s.system, *s.layout, model, model.trial);
  model.trial[3] = 0.4;  // softer still, and another one leaves rest
  model.trial[1] = 0.8;
  expectSolutionOf(*s.system, *s.layout, model, model.trial);
  model.trial = model.committed;  // a step retried from the committed state
  expectSolutionOf(*s.system, *s.layout, model, model.trial);
}

TEST(LinearSystem, SingleFactorsPreconditionToTheFullTolerance) {
  // Single factors are not exact, but the Krylov solvers (flexible GMRES) still reach 1e-12.
  for (auto choice : {LinearSolverChoice::CgCholesky, LinearSolverChoice::GmresCholesky})
    expectHeldMechanism(choice, {1.0, 3.0, 0.5}, LinearSolverSettings::FactorPrecision::Single);
}

TEST(LinearSystem, CgKeepsCholeskyFactorsWhileTheyPreconditionWell) {
  const std::vector<double> undamaged(SpringSystem::nodes - 1, 1.0);
  std::vector<double> oneSoftened = undamaged;
  oneSoftened[3] = 0.5;
  SpringSystem s(test::iterationLimitSettings(LinearSolverChoice::CgCholesky, 1e-12, 500, 3));
  LinearSolveReport r = s.expectExact(undamaged);
  EXPECT_EQ(r.factorizations, 1);
  EXPECT_LE(r.iterations, 2);  // its own factors: exact
  // One node softened: preconditioned eigenvalues {1, 0.5}, two iterations with the old factors.
  r = s.expectExact(oneSoftened);
  EXPECT_EQ(r.factorizations, 0);
  EXPECT_GE(r.iterations, 2);
  EXPECT_LE(r.iterations, 3);
  // All softened differently: still solved with the old factors, but too many iterations ...
  r = s.expectExact(distinctFactors(0));
  EXPECT_EQ(r.factorizations, 0);
  EXPECT_GT(r.iterations, 3);
  // ... so the next assembly is factorized again, and then preconditions exactly.
  r = s.expectExact(distinctFactors(0.5));
  EXPECT_EQ(r.factorizations, 1);
  EXPECT_LE(r.iterations, 2);
  EXPECT_EQ(s.system->factorizations(), 2);
}

TEST(LinearSystem, CgTakesNewCholeskyFactorsWhenTheOldOnesFail) {
  // At most 3 CG iterations: the old factors cannot solve the distinct softening, new ones can.
  SpringSystem s(test::iterationLimitSettings(LinearSolverChoice::CgCholesky, 1e-12, 3, 100));
  s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 1.0));
  const LinearSolveReport r = s.expectExact(distinctFactors(0));
  EXPECT_EQ(r.factorizations, 1);
  EXPECT_GT(r.iterations, 3);  // the failed attempt's included
}

TEST(LinearSystem, CgWithoutReuseFactorizesEveryAssembly) {
  SpringSystem s(test::iterationLimitSettings(LinearSolverChoice::CgCholesky, 1e-12, 500, 0));
  for (double shift : {0.0, 0.5, 1.0}) {
    const LinearSolveReport r = s.expectExact(distinctFactors(shift));
    EXPECT_EQ(r.factorizations, 1);
    EXPECT_LE(r.iterations, 2);
  }
}

// Factor reuse weighed by cost: the same sequence as above (exact, mildly stale, badly stale
// factors) keeps the first factors when a factorization is dear and renews them after the badly
// stale solve when it is cheap. A checkpoint's renewal forces new factors either way.
namespace {
LinearSolverSettings weighedByCost(double factorizationCost) {
  LinearSolverSettings settings{LinearSolverChoice::CgCholesky, 1e-12, 500};
  settings.factorReuse = LinearSolverSettings::FactorReuse::Cost;
  settings.factorizationCost = factorizationCost;
  return settings;
}

// Solves the undamaged system, one softened node, then two distinct softenings; returns the
// factorizations of each solve.
std::vector<int> factorizationsOfTheSequence(SpringSystem& s) {
  std::vector<double> oneSoftened(SpringSystem::nodes - 1, 1.0);
  oneSoftened[3] = 0.5;
  std::vector<int> counts;
  for (const auto& factors : {std::vector<double>(SpringSystem::nodes - 1, 1.0), oneSoftened, distinctFactors(0), distinctFactors(0.5)})
    counts.push_back(s.expectExact(factors).factorizations);
  return counts;
}
}  // namespace

TEST(LinearSystem, CostRuleKeepsDearFactorsThroughStaleSolves) {
  SpringSystem s(weighedByCost(1000));
  EXPECT_EQ(factorizationsOfTheSequence(s), (std::vector<int>{1, 0, 0, 0}));
  EXPECT_DOUBLE_EQ(s.system->factorizationCost(), 1000);
}

TEST(LinearSystem, CostRuleRenewsCheapFactorsOnceTheyCostMoreThanTheirAverage) {
  // Cost 2: the ~8 iterations with the badly stale factors exceed the average (2 + 1-2 + 2-3 + 8) / 3.
  SpringSystem s(weighedByCost(2));
  EXPECT_EQ(factorizationsOfTheSequence(s), (std::vector<int>{1, 0, 0, 1}));
}

TEST(LinearSystem, CostRuleEstimatesTheCostAndRenewsAtACheckpoint) {
  SpringSystem s(weighedByCost(0));
  EXPECT_EQ(s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 1.0)).factorizations, 1);
  EXPECT_GT(s.system->factorizationCost(), 0);  // from the factor's flops
  EXPECT_EQ(s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 0.9)).factorizations, 0);
  s.system->renewFactors();
  EXPECT_EQ(s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 0.8)).factorizations, 1);
}

// Inexact Newton's per-column tolerance: with stale factors CG needs ~8 iterations per column to
// 1e-12. A column allowed 1e-2 stops earlier and is solved only to about that; the other column
// keeps 1e-12; a requested tolerance tighter than the setting's is not applied.
TEST(LinearSystem, ColumnToleranceLoosensOnlyItsOwnColumn) {
  SpringSystem s(test::iterationLimitSettings(LinearSolverChoice::CgCholesky, 1e-12, 500, 100));
  s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 1.0));  // its factors are kept from here on
  const SpringModel softened(distinctFactors(0));
  s.system->assemble(softened);
  const Eigen::VectorXd load = mixedLoad(*s.layout, SpringSystem::nodes);
  std::vector<Eigen::VectorXd> tight, loose, tighter;
  const LinearSolveReport rTight = s.system->solve({load, load}, {0.0, 0.0}, tight);
  const LinearSolveReport rLoose = s.system->solve({load, load}, {0.0, 0.0}, loose, {0.0, 1e-2});
  const LinearSolveReport rTighter = s.system->solve({load, load}, {0.0, 0.0}, tighter, {1e-20, 1e-20});
  ASSERT_TRUE(rTight.converged && rLoose.converged && rTighter.converged);
  EXPECT_EQ(rTight.factorizations + rLoose.factorizations + rTighter.factorizations, 0);
  EXPECT_GE(rTight.iterations, 12);  // two columns of ~8
  EXPECT_LT(rLoose.iterations, rTight.iterations);
  EXPECT_GT(rLoose.iterations, rTight.iterations / 2);  // column 0 still to 1e-12
  EXPECT_EQ(rTighter.iterations, rTight.iterations);
  const double size = tight[0].norm();
  EXPECT_LT((loose[0] - tight[0]).norm(), 1e-9 * size);
  EXPECT_GT((loose[1] - tight[1]).norm(), 1e-8 * size);  // stopped early ...
  EXPECT_LT((loose[1] - tight[1]).norm(), 0.2 * size);   // ... near the solution
  EXPECT_LT((tighter[1] - tight[1]).norm(), 1e-9 * size);
  std::vector<Eigen::VectorXd> unused;
  EXPECT_THROW(s.system->solve({load, load}, {0.0, 0.0}, unused, {1e-2}), std::invalid_argument);
}

// The bordered Newton direction of path following in one GMRES solve (LinearSystem::solveBordered)
// against the two-solve form (a = K^-1 f, b = K^-1 r, dl from the constraint, dq = b + dl a), with
// the factors of an earlier matrix (stale: the softened springs' distinct eigenvalues), in double
// and single precision, for CMOD-like (c_l = 0) and energy-release-like (c_l != 0) constraints:
// the same direction to 1e-9, the constraint exactly, and fewer Krylov iterations than the two
// solves together (one Krylov space instead of two).
TEST(LinearSystem, BorderedSolveGivesTheTwoSolveDirectionInOneKrylovSolve) {
  for (auto choice : {LinearSolverChoice::GmresCholesky, LinearSolverChoice::CgCholesky})
  for (auto precision : {LinearSolverSettings::FactorPrecision::Double, LinearSolverSettings::FactorPrecision::Single})
    for (double cl : {0.0, 2.5e-7}) {
      LinearSolverSettings settings = test::iterationLimitSettings(choice, 1e-12, 500, 100);
      settings.factorPrecision = precision;
      SpringSystem s(settings);
      ASSERT_TRUE(s.system->solvesBordered());
      s.expectExact(std::vector<double>(SpringSystem::nodes - 1, 1.0));  // its factors are kept from here on
      const Eigen::VectorXd r = mixedLoad(*s.layout, SpringSystem::nodes);
      Eigen::VectorXd f = Eigen::VectorXd::Zero(r.size());
      for (int n = 1; n < SpringSystem::nodes; ++n) f.segment<6>(6 * n) = (1.0 + 0.2 * n) * acrossDirection();
      LinearFunctional c;  // an opening between two nodes, and a rotation
      c.terms = {{6 * 7 + 0, 1.0}, {6 * 3 + 0, -1.0}, {6 * 5 + 4, 0.01}};
      if (precision == LinearSolverSettings::FactorPrecision::Double) {
        // With the factors of this very matrix the bordering is the exact inverse: one iteration.
        Eigen::VectorXd dq, aF;
        double dl = 0;
        const LinearSolveReport exact = s.system->solveBordered(f, r, c, cl, 1.0, 1e-9, 1e-12, dq, dl, aF);
        EXPECT_TRUE(exact.converged);
        EXPECT_EQ(exact.iterations, 1) << "c_l " << cl;
      }
      const SpringModel softened(distinctFactors(0));
      s.system->assemble(softened);

      std::vector<Eigen::VectorXd> ab;
      const LinearSolveReport two = s.system->solve({f, r}, {0.0, 0.0}, ab);
      ASSERT_TRUE(two.converged);
      const double scale = 1.0 / std::fabs(c(ab[0]));
      const double rho = 0.3 * c(ab[1]) + 1e-9;
      const double dlTwo = (rho - c(ab[1])) / (c(ab[0]) + cl);
      const Eigen::VectorXd dqTwo = ab[1] + dlTwo * ab[0];

      Eigen::VectorXd dq, aF;
      double dl = 0;
      const LinearSolveReport one = s.system->solveBordered(f, r, c, cl, scale, rho, 1e-12, dq, dl, aF);
      ASSERT_TRUE(one.converged);
      EXPECT_EQ(one.factorizations, 0);
      EXPECT_NEAR(dl, dlTwo, 1e-9 * std::fabs(dlTwo)) << "c_l " << cl;
      EXPECT_LT((dq - dqTwo).norm(), 1e-9 * dqTwo.norm()) << "c_l " << cl;
      EXPECT_NEAR(c(dq) + cl * dl, rho, 1e-12 * std::fabs(rho));
      EXPECT_GT((aF - ab[0]).norm(), 1e-3 * ab[0].norm());  // the stale factors' F^-1 f, not K^-1 f
      EXPECT_LT(one.iterations, two.iterations) << "one bordered solve against two";
      EXPECT_GE(one.iterations, 4);  // the stale factors need iterations here too
    }
}

TEST(LinearSystem, BorderedSolveIsOnlyForCholeskyPreconditionedAugmented) {
  LinearSolverSettings settings = test::iterationLimitSettings(LinearSolverChoice::GmresCholesky, 1e-12, 500, 100);
  settings.borderedSolve = LinearSolverSettings::BorderedSolve::TwoSolves;
  EXPECT_FALSE(SpringSystem(settings).system->solvesBordered());
  EXPECT_TRUE(SpringSystem(test::iterationLimitSettings(LinearSolverChoice::CgCholesky, 1e-12, 500, 100)).system->solvesBordered());
  SpringSystem mueLu(test::iterationLimitSettings(LinearSolverChoice::CgMueLu, 1e-12, 500, 100));
  EXPECT_FALSE(mueLu.system->solvesBordered());
  mueLu.expectExact(std::vector<double>(SpringSystem::nodes - 1, 1.0));
  Eigen::VectorXd dq, aF;
  double dl = 0;
  const Eigen::VectorXd load = mixedLoad(*mueLu.layout, SpringSystem::nodes);
  EXPECT_THROW(mueLu.system->solveBordered(load, load, LinearFunctional{{{6, 1.0}}}, 0, 1, 0, 1e-8, dq, dl, aF), std::logic_error);
}
