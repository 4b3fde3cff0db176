// A small notched beam broken under CMOD control: through the peak to 30 % post-peak, energy
// balance at every step, 1 and 2 ranks.
#include <gtest/gtest.h>
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/path_following.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

TEST(FractureBeam, CmodControlledNotchedBeam) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  core::Specimen s;
  s.depth = 0.04;
  s.thickness = 0.04;
  s.span = 0.08704;
  s.overhang = 0.01;
  s.bandWidth = 0.03;
  s.notchDepth = 0.008;
  core::PlacementOptions o;
  o.dMin = 0.004;
  o.dMax = 0.008;
  o.nodeSpacing = 0.004;
  o.interfaceSpacing = 0.005;
  o.seed = 5;
  const core::MesoStructure band = core::buildMesoStructure(s, o);
  const core::BeamHexMesh mesh = core::buildBeamHexMesh(s, band.placement, 0.005);
  ElasticConstants c;
  c.matrixModulus = 29.1e9;
  c.aggregateModulus = 3 * c.matrixModulus;
  c.alpha = 0.266;
  const CoupledBeamModel elastic(band, mesh, c, 36.5e9, 0.19);
  core::CslParameters csl;
  csl.alpha = c.alpha;
  FractureModel model(elastic, csl);
  const RigidMaster plate = loadingPlate(band, 0.004);
  const DofLayout layout(model, threePointBendSupports(elastic, mesh), {plate}, ranks);
  LinearSystem system(model, layout, {LinearSolverChoice::CgMueLu, 1e-7, 5000}, MPI_COMM_WORLD);
  Eigen::VectorXd fRef = Eigen::VectorXd::Zero(layout.equationCount());
  fRef[6 * layout.masterNode(0) + 1] = -1;  // unit load downwards on the plate
  const LinearFunctional cmod = bottomOpeningGauge(band, 0.0, 0.005);
  PathFollowing path(model, system, fRef, layout.pad(selfWeight(model, 2400)), ControlKind::Functional, cmod, {}, MPI_COMM_WORLD);
  {
    system.assemble(model);
    std::vector<Eigen::VectorXd> q;
    for (int c = 1; c <= 2; ++c) {
      std::vector<Eigen::VectorXd> loads(c, fRef);
      const auto r = system.solve(loads, std::vector<double>(c, 0.0), q);
      std::printf("probe: %d rhs, %d its, %.3f s, assembly %.3f s\n", c, r.iterations, r.seconds, system.assemblySeconds());
    }
  }
  const auto start = std::chrono::steady_clock::now();
  StepOutcome o0 = path.applySelfWeight();
  ASSERT_TRUE(o0.converged) << o0.failure;
  double increment = 2e-6, peak = 0;
  int step = 0;
  while (step < 400) {
    const StepOutcome r = path.advance(path.state().control + increment);
    if (!r.converged) {
      if (rank == 0) std::printf("  cut back (%s)\n", r.failure.c_str());
      increment *= 0.5;
      ASSERT_GT(increment, 1e-9);
      continue;
    }
    ++step;
    const StepState& st = path.state();
    peak = std::max(peak, st.lambda);
    const double balance = (st.externalWork - st.energy.elastic - st.energy.dissipated) / st.externalWork;
    if (rank == 0)
      std::printf("%4d CMOD %.4e mm P %.1f N its %d lin %d dD %.2f W %.4e E %.4e D %.4e bal %.2e t %.1f\n", step, st.control * 1e3, st.lambda,
                  r.iterations, r.linearIterations, r.maxDamageIncrement, st.externalWork, st.energy.elastic, st.energy.dissipated, balance,
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    if (r.iterations < 6) increment *= 1.5;
    if (st.lambda < 0.3 * peak) break;
  }
}
