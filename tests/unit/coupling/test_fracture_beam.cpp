// Path following of a small notched beam with the CSL law: the control constraint holds
// exactly, the elastic start is linear, energy balances at every step, and the same steps on
// this communicator (1 or 2 ranks) give the serial result.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/path_following.hpp"
#include "tiny_beam.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {

struct Beam {
  core::Specimen specimen;
  core::MesoStructure band;
  core::BeamHexMesh mesh;
  std::unique_ptr<CoupledBeamModel> elastic;
  Beam() {
    specimen = test::tinyBeam(0.02, 0.012);
    core::PlacementOptions grains = test::coarseGrains();
    grains.interfaceSubdivision = 1;  // free rotations need every interface particle at an FE node
    band = core::buildMesoStructure(specimen, grains);
    mesh = core::buildBeamHexMesh(specimen, band.placement, test::kCoarseElementSize);
    // Free interface rotations: these tests are of the path following, and they were designed on
    // this model; with the slaved default the 20 mm band (two grains wide) cracks later and needs
    // about twice the Newton iterations (the slaving is tested in test_coupled_beam and by the
    // app_run_unnotched_crack run).
    elastic = std::make_unique<CoupledBeamModel>(band, mesh, test::calibratedConstants(), test::kFeModulus, test::kFePoissonRatio,
                                                 InterfaceRotations::Free);
  }
};

struct PathRun {
  std::unique_ptr<FractureModel> model;
  std::unique_ptr<DofLayout> layout;
  std::unique_ptr<LinearSystem> system;
  std::unique_ptr<PathFollowing> path;
  LinearFunctional cmod;
  PathRun(const Beam& b, ControlKind kind, MPI_Comm comm, LinearSolverChoice solver = LinearSolverChoice::CgMueLu,
          StiffnessKind stiffness = StiffnessKind::Secant, LineSearchKind lineSearch = LineSearchKind::None, int reuseFactors = 0,
          int stagnationIterations = 10, int tangentCheckIteration = 0, int linearMaxIterations = 5000,
          int tangentStallIterations = 0, bool stallRescue = false, double stallAcceptanceFactor = 1,
          double linearForcing = 0,  // these tests were designed with exact solves (to 1e-10)
          int unloadingChecks = 0) {
    int ranks = 1;
    MPI_Comm_size(comm, &ranks);
    core::CslParameters csl;
    csl.alpha = 0.266;
    csl.kc = 6.5e9;  // the value these tests were written with (the run default is 0.26 E_c = 7.566e9)
    model = std::make_unique<FractureModel>(*b.elastic, csl);
    layout = std::make_unique<DofLayout>(*model, threePointBendSupports(*b.elastic, b.mesh),
                                         std::vector<RigidMaster>{loadingPlate(b.band, 0.004)}, ranks);
    system = std::make_unique<LinearSystem>(*model, *layout, test::iterationLimitSettings(solver, 1e-10, linearMaxIterations, reuseFactors), comm);
    Eigen::VectorXd fRef = Eigen::VectorXd::Zero(layout->equationCount());
    fRef[6 * layout->masterNode(0) + 1] = -1;
    cmod = bottomOpeningGauge(b.band, 0.0, 0.006);
    PathSettings settings;
    settings.tolerance = 1e-4;
    settings.maxIterations = 60;
    settings.stiffness = stiffness;
    settings.lineSearch = lineSearch;
    settings.stagnationIterations = stagnationIterations;
    settings.tangentCheckIteration = tangentCheckIteration;
    settings.tangentStallIterations = tangentStallIterations;
    settings.stallRescue = stallRescue;
    settings.stallAcceptanceFactor = stallAcceptanceFactor;
    settings.linearForcing = linearForcing;
    settings.unloadingChecks = unloadingChecks;
    path = std::make_unique<PathFollowing>(*model, *system, fRef, layout->pad(selfWeight(*model, 2400)), kind, cmod, settings, comm);
  }
};

}  // namespace

TEST(FractureBeam, ElasticStartIsLinearUnderLoadControl) {
  const Beam b;
  PathRun run(b, ControlKind::Load, MPI_COMM_WORLD);
  const StepOutcome weight = run.path->applySelfWeight();
  ASSERT_TRUE(weight.converged) << weight.failure;
  const Eigen::VectorXd q0 = run.path->displacements();
  const StepOutcome first = run.path->advance(50.0);
  ASSERT_TRUE(first.converged) << first.failure;
  const Eigen::VectorXd q1 = run.path->displacements() - q0;
  ASSERT_TRUE(run.path->advance(100.0).converged);
  const Eigen::VectorXd q2 = run.path->displacements() - q0;
  EXPECT_NEAR(run.path->state().lambda, 100.0, 1e-12);
  // Under load control the control variable is the load (the run's next target is control + increment).
  EXPECT_EQ(run.path->state().control, run.path->state().lambda);
  EXPECT_LT((q2 - 2 * q1).norm() / q2.norm(), 1e-8);
  // Linear elastic so far: the work of the loads is the stored energy.
  const StepState& s = run.path->state();
  EXPECT_NEAR(s.externalWork / s.energy.elastic, 1.0, 1e-8);
  EXPECT_EQ(s.energy.dissipated, 0.0);
}

TEST(FractureBeam, CmodControlledCrackingBalancesEnergyAndMatchesSerial) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const Beam b;
  PathRun distributed(b, ControlKind::Functional, MPI_COMM_WORLD);
  PathRun serial(b, ControlKind::Functional, MPI_COMM_SELF);
  for (PathRun* r : {&distributed, &serial}) {
    const StepOutcome o = r->path->applySelfWeight();
    ASSERT_TRUE(o.converged) << o.failure;
  }
  double peak = 0, increment = 8e-6;
  bool softening = false;
  for (int step = 0; step < 6 && !softening; ++step) {
    const double target = distributed.path->state().control + increment;
    const StepOutcome a = distributed.path->advance(target), c = serial.path->advance(target);
    ASSERT_EQ(a.converged, c.converged) << "step " << step << ": " << a.failure << " / " << c.failure;
    if (!a.converged) {
      increment *= 0.5;
      continue;
    }
    const StepState& s = distributed.path->state();
    // The constraint holds exactly and the path is the serial one.
    EXPECT_NEAR(distributed.cmod(distributed.path->displacements()), target, 1e-12 * target);
    // (1e-3: both converge to the secant tolerance 1e-4 from Krylov solutions that differ at 1e-10.)
    EXPECT_NEAR(s.lambda / serial.path->state().lambda, 1.0, 1e-3) << "step " << step;
    // Energy: work of the plate load and the self-weight = elastic + dissipated, within 1 %.
    EXPECT_NEAR((s.energy.elastic + s.energy.dissipated) / s.externalWork, 1.0, 0.01) << "step " << step;
    peak = std::max(peak, s.lambda);
    softening = s.lambda < 0.99 * peak;
  }
  // (The post-peak branch is covered by the `mesofrac run` regression test.)
  EXPECT_GT(distributed.path->state().energy.dissipated, 0.0);
}

// The same CMOD steps into cracking with the secant, the consistent tangent (GMRES + MueLu, and
// GMRES preconditioned by the secant's Cholesky factors), the secant with NOX's backtracking line
// search and the secant with CG preconditioned by Cholesky factors of earlier iterations: the same
// equilibrium path (to the tolerance), the tangent needs far fewer Newton iterations once facets
// crack, and CG+Cholesky does the secant's iterations with fewer factorizations than iterations.
TEST(FractureBeam, TangentAndLineSearchFollowTheSecantPath) {
  const Beam b;
  PathRun secant(b, ControlKind::Functional, MPI_COMM_WORLD);
  PathRun tangent(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresMueLu, StiffnessKind::Tangent);
  PathRun search(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::CgMueLu, StiffnessKind::Secant,
                 LineSearchKind::Backtrack);
  PathRun cholesky(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  PathRun reused(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::CgCholesky, StiffnessKind::Secant,
                 LineSearchKind::None, 10);
  PathRun* runs[] = {&secant, &tangent, &search, &cholesky, &reused};
  for (PathRun* r : runs) ASSERT_TRUE(r->path->applySelfWeight().converged);
  int iterations[5] = {0, 0, 0, 0, 0};
  const double increments[] = {4e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6};
  for (int step = 0; step < 6; ++step) {
    const double increment = increments[step];
    const double target = secant.path->state().control + increment;
    for (int k = 0; k < 5; ++k) {
      const StepOutcome o = runs[k]->path->advance(target);
      ASSERT_TRUE(o.converged) << "run " << k << " step " << step << ": " << o.failure;
      iterations[k] += o.iterations;
      EXPECT_NEAR(runs[k]->cmod(runs[k]->path->displacements()), target, 1e-9 * target);
      const StepState& s = runs[k]->path->state();
      EXPECT_NEAR((s.energy.elastic + s.energy.dissipated) / s.externalWork, 1.0, 0.01) << "run " << k << " step " << step;
    }
    EXPECT_NEAR(tangent.path->state().lambda / secant.path->state().lambda, 1.0, 2e-3) << "step " << step;
    EXPECT_NEAR(search.path->state().lambda / secant.path->state().lambda, 1.0, 2e-3) << "step " << step;
    EXPECT_NEAR(cholesky.path->state().lambda / secant.path->state().lambda, 1.0, 2e-3) << "step " << step;
    // The same secant iterations, only the linear solver differs (both to 1e-10).
    EXPECT_NEAR(reused.path->state().lambda / secant.path->state().lambda, 1.0, 1e-6) << "step " << step;
  }
  EXPECT_NEAR(iterations[4], iterations[0], 1);
  EXPECT_LT(2 * reused.system->factorizations(), iterations[4]) << reused.system->factorizations() << " factorizations";
  EXPECT_GT(secant.path->state().energy.dissipated, 0.0);  // the steps did crack facets
  EXPECT_LT(2 * iterations[1], iterations[0]) << "tangent " << iterations[1] << " vs secant " << iterations[0];
  EXPECT_LT(2 * iterations[3], iterations[0]) << "tangent (GMRES+Cholesky) " << iterations[3] << " vs secant " << iterations[0];
  if (std::getenv("MESOFRAC_VERBOSE"))
    std::printf("Newton iterations: secant %d, tangent %d, secant + backtracking %d, tangent with GMRES+Cholesky %d, secant with "
                "CG+Cholesky %d (%lld factorizations)\n",
                iterations[0], iterations[1], iterations[2], iterations[3], iterations[4], reused.system->factorizations());
}

// Inexact Newton (Linear Forcing 0.1): the tangent's Newton corrections solved only to a tenth of
// what the balance test allows reach the same equilibria (within the tolerance's reach) with fewer
// GMRES iterations; the control constraint and the energy balance hold as tightly as before.
TEST(FractureBeam, InexactNewtonFollowsTheSamePathWithFewerKrylovIterations) {
  const Beam b;
  PathRun exact(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  PathRun inexact(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                  LineSearchKind::None, 0, 10, 0, 5000, 0, false, 1, 0.1);
  ASSERT_TRUE(exact.path->applySelfWeight().converged);
  ASSERT_TRUE(inexact.path->applySelfWeight().converged);
  int krylov[2] = {0, 0}, newton[2] = {0, 0};
  double largestDifference = 0;  // of the loads, relative
  const double increments[] = {4e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6};
  for (int step = 0; step < 6; ++step) {
    const double target = exact.path->state().control + increments[step];
    PathRun* runs[] = {&exact, &inexact};
    for (int k = 0; k < 2; ++k) {
      const StepOutcome o = runs[k]->path->advance(target);
      ASSERT_TRUE(o.converged) << "run " << k << " step " << step << ": " << o.failure;
      EXPECT_LE(o.residual, 1e-4);
      krylov[k] += o.linearIterations;
      newton[k] += o.iterations;
      EXPECT_NEAR(runs[k]->cmod(runs[k]->path->displacements()), target, 1e-9 * target);
      const StepState& s = runs[k]->path->state();
      EXPECT_NEAR((s.energy.elastic + s.energy.dissipated) / s.externalWork, 1.0, 0.01) << "run " << k << " step " << step;
    }
    const double difference = std::fabs(inexact.path->state().lambda / exact.path->state().lambda - 1.0);
    EXPECT_LT(difference, 1e-4) << "step " << step;
    largestDifference = std::max(largestDifference, difference);
  }
  EXPECT_GT(exact.path->state().energy.dissipated, 0.0);
  EXPECT_NEAR(inexact.path->state().energy.dissipated / exact.path->state().energy.dissipated, 1.0, 0.02);
  EXPECT_LE(newton[1], newton[0] + 6);  // at most one more Newton iteration per step
  EXPECT_LT(2 * krylov[1], krylov[0]) << "GMRES iterations: inexact " << krylov[1] << ", exact " << krylov[0];
  if (std::getenv("MESOFRAC_VERBOSE"))
    std::printf("inexact Newton: %d Newton / %d GMRES iterations; exact: %d / %d; loads within %.1e\n", newton[1], krylov[1],
                newton[0], krylov[0], largestDifference);
}

// Energy release control (tangent with GMRES+Cholesky): from the same cracked state, a step that
// prescribes the energy a CMOD step dissipated lands on that CMOD step's equilibrium; the step
// dissipates exactly the prescribed energy by the constraint's measure and, to the accept check's
// 10 %, by the contacts' own; right after the self-weight (nothing dissipated yet) the step is
// refused with its reason; and a step small enough for its predictor to be in equilibrium is it.
TEST(FractureBeam, EnergyReleaseStepLandsOnTheCmodStepThatDissipatesAsMuch) {
  const Beam b;
  PathRun byCmod(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  PathRun byEnergy(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  for (PathRun* r : {&byCmod, &byEnergy}) ASSERT_TRUE(r->path->applySelfWeight().converged);
  const StepOutcome early = byEnergy.path->advanceDissipation(1e-6);
  EXPECT_FALSE(early.converged);
  EXPECT_NE(early.failure.find("needs a previous step that dissipates"), std::string::npos) << early.failure;
  const double increments[] = {4e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6};
  for (double increment : increments) {
    const double target = byCmod.path->state().control + increment;
    for (PathRun* r : {&byCmod, &byEnergy}) {
      const StepOutcome o = r->path->advance(target);
      ASSERT_TRUE(o.converged) << o.failure;
    }
  }
  ASSERT_GT(byEnergy.path->lastIncrement().dissipation, 0.0);  // cracking has started
  const double before = byEnergy.path->state().energy.dissipated;
  const StepOutcome a = byCmod.path->advance(byCmod.path->state().control + 2e-6);
  ASSERT_TRUE(a.converged) << a.failure;
  const double released = byCmod.path->lastIncrement().dissipation;
  const StepOutcome e = byEnergy.path->advanceDissipation(released);
  ASSERT_TRUE(e.converged) << e.failure;
  EXPECT_NEAR(byEnergy.path->lastIncrement().dissipation, released, 1e-9 * released);
  EXPECT_NEAR(byEnergy.path->state().energy.dissipated - before, released, 0.1 * released);
  EXPECT_NEAR(byEnergy.path->state().lambda / byCmod.path->state().lambda, 1.0, 5e-4);
  EXPECT_NEAR(byEnergy.cmod(byEnergy.path->displacements()) / byCmod.cmod(byCmod.path->displacements()), 1.0, 5e-4);
  const StepState& s = byEnergy.path->state();
  EXPECT_NEAR((s.energy.elastic + s.energy.dissipated) / s.externalWork, 1.0, 0.01);
  EXPECT_LE(e.iterations, 10) << "the tangent converges in a few iterations from the predictor";
  if (std::getenv("MESOFRAC_VERBOSE"))
    std::printf("energy release step: %.6g J, %d Newton its; load %.6g vs %.6g N; CMOD %.6g vs %.6g m\n", released, e.iterations,
                s.lambda, byCmod.path->state().lambda, byEnergy.cmod(byEnergy.path->displacements()),
                byCmod.cmod(byCmod.path->displacements()));
  // A step small enough that its predictor (the last increment, scaled) is already in equilibrium
  // is that predictor, without a Newton iteration (each could start a cycle above the tolerance:
  // Hoover Ce's step 80); it still dissipates what it was given and balances energy.
  const double tiny = 1e-3 * released, beforeTiny = byEnergy.path->state().energy.dissipated;
  const Eigen::VectorXd previous = byEnergy.path->lastIncrement().dq;
  const StepOutcome t = byEnergy.path->advanceDissipation(tiny);
  ASSERT_TRUE(t.converged) << t.failure;
  EXPECT_EQ(t.iterations, 0);
  EXPECT_LE(t.residual, 1e-4);
  const Eigen::VectorXd& step = byEnergy.path->lastIncrement().dq;  // along the previous increment
  EXPECT_LT((step - step.dot(previous) / previous.squaredNorm() * previous).norm(), 1e-9 * step.norm());
  EXPECT_NEAR(byEnergy.path->lastIncrement().dissipation, tiny, 1e-6 * tiny);
  EXPECT_NEAR(byEnergy.path->state().energy.dissipated - beforeTiny, tiny, 0.1 * tiny);
  EXPECT_NEAR((s.energy.elastic + s.energy.dissipated) / s.externalWork, 1.0, 0.01);
}

// NOX's stagnation test ends a step whose out-of-balance stopped decreasing instead of iterating on
// to Maximum Iterations: the same 12 small CMOD steps into cracking take the same iterations with
// and without it, and a step 40x too large is given up after a few iterations with the reason
// instead of after all 60.
TEST(FractureBeam, StagnatingStepIsGivenUpEarly) {
  const Beam b;
  PathRun patient(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::DirectCholesky, StiffnessKind::Secant,
                  LineSearchKind::None, 0, 0);
  PathRun impatient(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::DirectCholesky, StiffnessKind::Secant,
                    LineSearchKind::None, 0, 3);
  for (PathRun* r : {&patient, &impatient}) ASSERT_TRUE(r->path->applySelfWeight().converged);
  for (int step = 0; step < 12; ++step) {
    const double target = patient.path->state().control + 2e-6;
    const StepOutcome p = patient.path->advance(target), i = impatient.path->advance(target);
    ASSERT_TRUE(p.converged && i.converged) << "step " << step << ": " << p.failure << " / " << i.failure;
    EXPECT_EQ(p.iterations, i.iterations) << "step " << step;
  }
  const double target = patient.path->state().control + 8e-5;
  const StepOutcome p = patient.path->advance(target), i = impatient.path->advance(target);
  ASSERT_FALSE(p.converged);
  ASSERT_FALSE(i.converged);
  EXPECT_EQ(p.iterations, 60) << p.failure;
  EXPECT_LT(i.iterations, 60);
  EXPECT_NE(i.failure.find("did not decrease in 3 consecutive Newton iterations"), std::string::npos) << i.failure;
}

namespace {

// Six small CMOD steps into cracking on the plain tangent and on one with a rule that gives up
// attempts: the same iterations and loads bit for bit (a converging tangent attempt is never caught;
// before Scotch's ordering was made deterministic the two differed by up to 2.8e-12 of the load on
// 2 ranks). Then one step 40x too large (or `largeIncrement`) on both, whose outcomes are returned.
// The six small steps alike on both runs (`beforeEachStep` may set up the second one), then one of
// `largeIncrement` (none if it is 0).
void smallStepsThenOneTooLarge(PathRun& plain, PathRun& ruled, StepOutcome& plainLarge, StepOutcome& ruledLarge,
                               double largeIncrement = 8e-5, const std::function<void()>& beforeEachStep = {}) {
  for (PathRun* r : {&plain, &ruled}) ASSERT_TRUE(r->path->applySelfWeight().converged);
  const double increments[] = {4e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6};
  for (double increment : increments) {
    const double target = plain.path->state().control + increment;
    if (beforeEachStep) beforeEachStep();
    const StepOutcome u = plain.path->advance(target), c = ruled.path->advance(target);
    ASSERT_TRUE(u.converged && c.converged) << u.failure << " / " << c.failure;
    EXPECT_EQ(u.iterations, c.iterations);
    EXPECT_EQ(ruled.path->state().lambda, plain.path->state().lambda);
  }
  if (largeIncrement <= 0) return;
  const double target = plain.path->state().control + largeIncrement;
  plainLarge = plain.path->advance(target);
  ruledLarge = ruled.path->advance(target);
  if (std::getenv("MESOFRAC_VERBOSE"))
    std::printf("40x step: plain %d its (%s); with the rule %d its (%s)\n", plainLarge.iterations, plainLarge.failure.c_str(),
                ruledLarge.iterations, ruledLarge.failure.c_str());
}

// The tangent with GMRES+Cholesky (100 iterations), the stall rule and its rescue, under CMOD control:
// the runs of the damage-limit tests.
PathRun tangentRun(const Beam& b) {
  return PathRun(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                 LineSearchKind::None, 0, 0, 0, 100, 6, true);
}

}  // namespace

// The tangent's progress check: in the step 40x too large the attempt is given up at the check
// iteration, with the reason, where without the check it runs to Tangent Iterations (no secant
// fallback: the step's damage jump is too large). GMRES is capped at 100 iterations. The check is
// for a step's first attempt (the step loop turns it off for the attempts after a cut-back): off,
// the same attempt runs as the unchecked one.
TEST(FractureBeam, WanderingTangentAttemptIsGivenUpAtTheCheckIteration) {
  const Beam b;
  PathRun unchecked(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                    LineSearchKind::None, 0, 0, 0, 100);
  PathRun checked(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                  LineSearchKind::None, 0, 0, 6, 100);
  StepOutcome u, c;
  smallStepsThenOneTooLarge(unchecked, checked, u, c);
  ASSERT_FALSE(u.converged);
  ASSERT_FALSE(c.converged);
  EXPECT_EQ(c.iterations, 6);
  EXPECT_NE(c.failure.find("the out-of-balance after 6 Newton iterations"), std::string::npos) << c.failure;
  EXPECT_EQ(u.iterations, 20) << u.failure;
  checked.path->setProgressCheck(false);
  const StepOutcome again = checked.path->advance(checked.path->state().control + 8e-5);
  ASSERT_FALSE(again.converged);
  EXPECT_EQ(again.iterations, u.iterations) << again.failure;
  EXPECT_EQ(again.failure.find("the out-of-balance after"), std::string::npos) << again.failure;
}

// The tangent's stall rule, the same way: the step 40x too large is given up before Tangent
// Iterations with the stall as the reason.
TEST(FractureBeam, CyclingTangentAttemptIsGivenUpByTheStallRule) {
  const Beam b;
  PathRun plain(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                LineSearchKind::None, 0, 0, 0, 100);
  PathRun stalling(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                   LineSearchKind::None, 0, 0, 0, 100, 6);
  StepOutcome u, c;
  smallStepsThenOneTooLarge(plain, stalling, u, c);
  ASSERT_FALSE(u.converged);
  ASSERT_FALSE(c.converged);
  EXPECT_GE(c.iterations, 6);
  EXPECT_LT(c.iterations, 20);
  EXPECT_NE(c.failure.find("did not halve in the last 6"), std::string::npos) << c.failure;
  EXPECT_EQ(u.iterations, 20) << u.failure;
}

// The stall rescue: a step 20x the small ones, whose tangent attempt cycles at an out-of-balance of
// 0.40 and is given up by the stall rule, reaches equilibrium from its best iterate with
// backtracking (here a damage jump above the limit then refuses it, as a converged step must be
// refused; the caller halves it). Without the rescue the attempt ends at the stall.
TEST(FractureBeam, StalledTangentAttemptIsRescuedByBacktracking) {
  const Beam b;
  PathRun stalling(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                   LineSearchKind::None, 0, 0, 0, 100, 6);
  PathRun rescued(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                  LineSearchKind::None, 0, 0, 0, 100, 6, true);
  StepOutcome s, r;  // the six small steps: no stall, no rescue, the same iterations and loads
  smallStepsThenOneTooLarge(stalling, rescued, s, r, 4e-5);
  ASSERT_FALSE(s.converged);
  EXPECT_FALSE(s.damageRefused);
  EXPECT_NE(s.failure.find("did not halve in the last 6"), std::string::npos) << s.failure;
  EXPECT_GT(s.residual, 0.1);
  EXPECT_TRUE(r.damageRefused) << r.failure;  // it converged
  EXPECT_LE(r.residual, 1e-4) << r.failure;
  EXPECT_GT(r.iterations, s.iterations);  // both attempts counted
  // A refused step leaves the committed state as it was: the same on both.
  EXPECT_EQ(rescued.path->state().lambda, stalling.path->state().lambda);
}

// The retry of a step refused for its damage jump starts at the fraction of the way to the refused
// equilibrium that its smaller increment is (PathFollowing::refusedStart): the same equilibrium as the
// step taken without the refused attempt before it, in fewer Newton iterations.
TEST(FractureBeam, ARefusedStepsRetryStartsOnTheLineToItsEquilibrium) {
  const Beam b;
  PathRun refusedFirst = tangentRun(b), direct = tangentRun(b);
  StepOutcome s, r;
  smallStepsThenOneTooLarge(direct, refusedFirst, s, r, 0.0);
  r = refusedFirst.path->advance(refusedFirst.path->state().control + 4e-5);
  ASSERT_TRUE(r.damageRefused) << r.failure;
  // Halved until the damage jump is allowed (each refused attempt is the next one's line).
  double increment = 4e-5;
  StepOutcome retry;
  for (int halvings = 0; halvings < 8 && !retry.converged; ++halvings) {
    increment *= 0.5;
    retry = refusedFirst.path->advance(direct.path->state().control + increment);
    ASSERT_TRUE(retry.converged || retry.damageRefused) << retry.failure;
  }
  ASSERT_TRUE(retry.converged);
  const double target = direct.path->state().control + increment;
  const StepOutcome fresh = direct.path->advance(target);  // no refused attempt before it
  ASSERT_TRUE(fresh.converged) << fresh.failure;
  if (std::getenv("MESOFRAC_VERBOSE"))
    std::printf("increment %g: retry %d Newton iterations, fresh %d\n", increment, retry.iterations, fresh.iterations);
  EXPECT_NEAR(refusedFirst.path->state().lambda, direct.path->state().lambda, 1e-3 * std::fabs(direct.path->state().lambda));
  EXPECT_NEAR(refusedFirst.path->state().control, target, 1e-12);
  EXPECT_LT(retry.iterations, fresh.iterations) << "from the line to the refused equilibrium against from the committed state";
}

// The damage limit waived (Solver/Accept Damage At Minimum Increment: the retry of a step refused at the
// minimum increment): the attempt refused for its damage jump converges to the same equilibrium, is
// committed, and says how far the damage grew; the limit applies again to the next attempt.
TEST(FractureBeam, AWaivedDamageLimitTakesTheRefusedEquilibrium) {
  const Beam b;
  PathRun refused = tangentRun(b), waived = tangentRun(b);
  StepOutcome s, r;
  smallStepsThenOneTooLarge(waived, refused, s, r, 0.0);
  const double target = refused.path->state().control + 4e-5;
  r = refused.path->advance(target);
  ASSERT_TRUE(r.damageRefused) << r.failure;
  EXPECT_GT(r.maxDamageIncrement, 0.5);
  waived.path->setDamageLimitWaived(true);
  const StepOutcome w = waived.path->advance(target);
  waived.path->setDamageLimitWaived(false);
  ASSERT_TRUE(w.converged) << w.failure;
  EXPECT_FALSE(w.damageRefused);
  EXPECT_NEAR(w.maxDamageIncrement, r.maxDamageIncrement, 1e-6);  // the same equilibrium as the refused attempt
  EXPECT_NEAR(waived.path->state().control, target, 1e-12);      // committed
  const StepOutcome again = waived.path->advance(waived.path->state().control + 4e-4);
  EXPECT_FALSE(again.converged && again.maxDamageIncrement > 0.5) << "the limit holds again once the waiver is lifted";
}

// Unloading checks (the stall rescue's, Solver/Unloading Checks; the path is tested by the app test
// run_unloading_checks): a contact whose damage grows at the trial state is taken with its secant by
// the tangent once it is flagged as unloading, and only then; the other contacts keep their tangent.
TEST(FractureBeam, UnloadingContactsTakeTheirSecantInTheTangent) {
  const Beam b;
  PathRun checked(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  ASSERT_TRUE(checked.path->applySelfWeight().converged);
  for (double increment : {4e-6, 2e-6, 2e-6, 2e-6, 2e-6, 2e-6}) {
    const StepOutcome o = checked.path->advance(checked.path->state().control + increment);
    ASSERT_TRUE(o.converged) << o.failure;
  }
  ASSERT_GT(checked.path->state().energy.dissipated, 0.0);
  FractureModel& model = *checked.model;
  const Eigen::VectorXd ahead = checked.path->displacements() + 4 * checked.path->lastIncrement().dq;
  model.updateTrial(ahead, checked.system->localElements());
  std::vector<std::size_t> growing;
  for (std::size_t e : checked.system->localElements())
    if (model.isContact(e) && model.damageGrows(e)) growing.push_back(e);
  ASSERT_GE(growing.size(), 2u);
  const std::size_t flagged = growing.front(), other = growing.back();
  auto stiffness = [&](std::size_t e, StiffnessKind kind) {
    model.setStiffnessKind(kind);
    Eigen::MatrixXd k = model.elementStiffness(e);
    model.setStiffnessKind(StiffnessKind::Tangent);
    return k;
  };
  const Eigen::MatrixXd tangent = stiffness(flagged, StiffnessKind::Tangent), secant = stiffness(flagged, StiffnessKind::Secant);
  const Eigen::MatrixXd otherTangent = stiffness(other, StiffnessKind::Tangent);
  EXPECT_GT((tangent - secant).norm(), 1e-3 * secant.norm());
  std::vector<char> unloading(model.contactCount(), 0);
  unloading[flagged] = 1;
  model.setUnloadingContacts(unloading);
  EXPECT_EQ((stiffness(flagged, StiffnessKind::Tangent) - secant).norm(), 0.0);
  EXPECT_EQ((stiffness(other, StiffnessKind::Tangent) - otherTangent).norm(), 0.0);
  model.setUnloadingContacts({});
  EXPECT_EQ((stiffness(flagged, StiffnessKind::Tangent) - tangent).norm(), 0.0);
  model.revert(checked.system->localElements());
}

// The out-of-balance is measured against the reference load when that is larger than the current
// one (Solver/Out-of-Balance Reference: 'Largest Load' passes the peak so far): one below the
// current load changes nothing, bit for bit; one 1e8 times the current load lets a cracking step
// pass after its first Newton iteration, where the plain tangent needs more.
TEST(FractureBeam, OutOfBalanceIsMeasuredAgainstTheReferenceLoad) {
  const Beam b;
  PathRun plain(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  PathRun referenced(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent);
  StepOutcome p, r;
  smallStepsThenOneTooLarge(plain, referenced, p, r, 0.0,
                            [&] { referenced.path->setReferenceLoad(0.5 * referenced.path->state().lambda); });
  ASSERT_GT(plain.path->state().energy.dissipated, 0.0);  // cracking
  const double target = plain.path->state().control + 2e-6;
  referenced.path->setReferenceLoad(1e8 * referenced.path->state().lambda);
  p = plain.path->advance(target);
  r = referenced.path->advance(target);
  ASSERT_TRUE(p.converged && r.converged) << p.failure << " / " << r.failure;
  EXPECT_GT(p.iterations, 1);
  EXPECT_EQ(r.iterations, 1);
  EXPECT_LE(r.residual, 1e-4);
  EXPECT_NEAR(referenced.cmod(referenced.path->displacements()), target, 1e-9 * target);  // the constraint still holds
}

// Stall acceptance (Solver/Stall Acceptance Factor): past the peak, a step whose tangent attempt
// and its rescue both stall at a best out-of-balance within 10x the tolerance is accepted at that
// iterate, where the strict run fails it (then the secant fallback, or a cut-back). The run steps
// both alike (the same increments, the same loads) up to there; the accepted state meets the CMOD
// constraint exactly, the damage limit, and the energy balance within 1 %.
TEST(FractureBeam, StalledStepWithinTheFactorIsAcceptedAtItsBestIterate) {
  // An opt-in (off by default) that takes ~80 s per run: on 1 rank only (the rest of this file
  // shows that the path is the same on 2).
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks > 1) GTEST_SKIP() << "1 rank only";
  const Beam b;
  PathRun strict(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                 LineSearchKind::None, 0, 0, 0, 100, 6, true, 1.0);
  PathRun relaxed(b, ControlKind::Functional, MPI_COMM_WORLD, LinearSolverChoice::GmresCholesky, StiffnessKind::Tangent,
                  LineSearchKind::None, 0, 0, 0, 100, 6, true, 10.0);
  for (PathRun* r : {&strict, &relaxed}) ASSERT_TRUE(r->path->applySelfWeight().converged);
  double increment = 4e-6, peak = 0;
  bool accepted = false;
  for (int step = 0; step < 80 && !accepted; ++step) {
    const double target = strict.path->state().control + increment;
    const StepOutcome s = strict.path->advance(target), r = relaxed.path->advance(target);
    if (r.stallAccepted) {
      accepted = true;
      EXPECT_FALSE(s.converged) << "step " << step;
      EXPECT_NE(s.failure.find("did not halve in the last 6"), std::string::npos) << s.failure;
      EXPECT_GT(r.residual, 1e-4);
      EXPECT_LE(r.residual, 1e-3);
      EXPECT_LT(r.iterations, s.iterations);  // no secant fallback
      EXPECT_LT(relaxed.path->state().lambda, peak);  // past the peak
      EXPECT_NEAR(relaxed.cmod(relaxed.path->displacements()), target, 1e-9 * target);
      EXPECT_LE(r.maxDamageIncrement, 0.5);
      const StepState& st = relaxed.path->state();
      EXPECT_NEAR((st.energy.elastic + st.energy.dissipated) / st.externalWork, 1.0, 0.01);
      break;
    }
    ASSERT_EQ(s.converged, r.converged) << "step " << step << ": " << s.failure << " / " << r.failure;
    ASSERT_EQ(s.iterations, r.iterations) << "step " << step;
    ASSERT_EQ(strict.path->state().lambda, relaxed.path->state().lambda) << "step " << step;
    peak = std::max(peak, strict.path->state().lambda);
    increment = s.converged ? std::min(1.5 * increment, 1e-5) : 0.5 * increment;
  }
  EXPECT_TRUE(accepted) << "no step was accepted at its stalled best iterate";
}
