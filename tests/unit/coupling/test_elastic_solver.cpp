// Elastic solve of a discrete prism under uniaxial compression on 1 or 2 ranks: direct and
// iterative solvers agree, the distributed solution equals a serial one, the response is a
// homogeneous strain field whose moduli we identify (EVSB 2015 section 3.1).
#include <gtest/gtest.h>
#include <mpi.h>

#include <Eigen/Dense>
#include <cmath>
#include <cstdio>

#include "mesofrac/coupling/elastic_identification.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {
const double kSide = 0.04, kStrain = -1e-4;

core::MesoStructure prism() {
  core::Specimen s;
  s.kind = core::Specimen::Kind::Prism;
  s.length = s.depth = s.thickness = kSide;
  core::PlacementOptions o;
  o.dMin = 0.003;
  o.dMax = 0.008;
  o.nodeSpacing = 0.003;
  o.seed = 4;
  return core::buildMesoStructure(s, o);
}

double relative(const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return (a - b).norm() / b.norm(); }
}  // namespace

TEST(ElasticSolver, DirectAndIterativeAgreeAndMatchASerialSolve) {
  const core::MesoStructure meso = prism();
  const DiscreteModel model(meso, ElasticConstants());
  const auto bc = uniaxialCompression(meso, kStrain);
  const ElasticSolution direct = solveElastic(model, bc, LinearSolverChoice::DirectKlu2, 0, MPI_COMM_WORLD);
  const ElasticSolution serial = solveElastic(model, bc, LinearSolverChoice::DirectKlu2, 0, MPI_COMM_SELF);
  EXPECT_LT(relative(direct.dofs, serial.dofs), 1e-10);  // the same model on any number of ranks
  const ElasticSolution cholesky = solveElastic(model, bc, LinearSolverChoice::DirectCholesky, 0, MPI_COMM_WORLD);
  EXPECT_TRUE(cholesky.converged);
  EXPECT_LT(relative(cholesky.dofs, serial.dofs), 1e-10);
  const ElasticSolution mueLu = solveElastic(model, bc, LinearSolverChoice::CgMueLu, 1e-10, MPI_COMM_WORLD);
  const ElasticSolution ifpack2 = solveElastic(model, bc, LinearSolverChoice::CgIfpack2, 1e-10, MPI_COMM_WORLD);
  const ElasticSolution gmres = solveElastic(model, bc, LinearSolverChoice::GmresMueLu, 1e-10, MPI_COMM_WORLD);
  EXPECT_TRUE(gmres.converged);
  EXPECT_LT(relative(gmres.dofs, direct.dofs), 1e-6);
  EXPECT_TRUE(mueLu.converged);
  EXPECT_TRUE(ifpack2.converged);
  EXPECT_LT(relative(mueLu.dofs, direct.dofs), 1e-6);
  EXPECT_LT(relative(ifpack2.dofs, direct.dofs), 1e-6);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("elastic prism: %lld DOFs; KLU2 %.3f s; Cholesky (Tacho) %.3f s; CG+MueLu %d iterations %.3f s; CG+Ifpack2 SGS %d iterations %.3f s\n",
                direct.globalDofs, direct.solveSeconds, cholesky.solveSeconds, mueLu.iterations, mueLu.solveSeconds, ifpack2.iterations,
                ifpack2.solveSeconds);
}

TEST(ElasticSolver, UniaxialCompressionIsHomogeneousAndGivesTheMacroscopicModuli) {
  const core::MesoStructure meso = prism();
  const ElasticIdentification id = identifyElasticConstants(meso, ElasticConstants(), MPI_COMM_WORLD);
  // The inside strain is close to the applied one; the rest goes into the softer surface layer
  // (zero-radius surface nodes: matrix-only contacts). The field inside is affine.
  EXPECT_GT(id.innerStrainRatio, 0.75);
  EXPECT_LE(id.innerStrainRatio, 1.0);
  EXPECT_LT(id.fitResidual, 0.05);
  // E_c = 25 GPa, alpha = 0.29, E_a = 3 E_c (EVSB 2015: 36.5 GPa and 0.19 on their geometry).
  EXPECT_GT(id.youngModulus, 25e9);
  EXPECT_LT(id.youngModulus, 75e9);
  EXPECT_GT(id.poissonRatio, 0.05);
  EXPECT_LT(id.poissonRatio, 0.35);
  // Linear in E_c, independent of it for nu.
  ElasticConstants doubled;
  doubled.matrixModulus *= 2;
  doubled.aggregateModulus *= 2;
  const ElasticIdentification twice = identifyElasticConstants(meso, doubled, MPI_COMM_WORLD);
  EXPECT_NEAR(twice.youngModulus / id.youngModulus, 2.0, 1e-6);
  EXPECT_NEAR(twice.poissonRatio, id.poissonRatio, 1e-7);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("identified on a 40 mm prism (d 3-8 mm): E = %.2f GPa, nu = %.3f (fit residual %.3f; inner strain "
                "%.3f of the applied; %d grains fitted)\n",
                id.youngModulus / 1e9, id.poissonRatio, id.fitResidual, id.innerStrainRatio, id.grainsFitted);
}

TEST(ElasticSolver, CalibrationHitsTheTargetModuli) {
  const core::MesoStructure meso = prism();
  const ElasticCalibration c = calibrateElasticConstants(meso, 36.5e9, 0.19, 3.0, MPI_COMM_WORLD);
  EXPECT_NEAR(c.achieved.poissonRatio, 0.19, 2e-4);
  EXPECT_NEAR(c.achieved.youngModulus / 36.5e9, 1.0, 1e-6);
  EXPECT_NEAR(c.constants.aggregateModulus, 3 * c.constants.matrixModulus, 1.0);
  EXPECT_THROW(calibrateElasticConstants(meso, 36.5e9, 0.49, 3.0, MPI_COMM_WORLD), std::invalid_argument);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (rank == 0)
    std::printf("calibrated for E = 36.5 GPa, nu = 0.19 (E_a = 3 E_c): E_c = %.2f GPa, alpha = %.4f (%d solves)\n",
                c.constants.matrixModulus / 1e9, c.constants.alpha, c.evaluations);
}
