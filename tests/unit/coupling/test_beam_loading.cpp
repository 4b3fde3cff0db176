// Loads and supports of the coupled beam: node volumes sum to the beam's volume, the supports
// carry exactly the self-weight, and a force on the rigid loading plate is the reaction of the
// same plate displacement prescribed node by node; distributed equals serial.
#include <gtest/gtest.h>
#include <mpi.h>

#include <cmath>
#include <numeric>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/elastic_solver.hpp"
#include "tiny_beam.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {

// Translations only: a zero-radius surface node whose contacts' centroids lie nearly on one line
// has a (nearly) free spin, which the solvers settle differently without affecting anything else.
Eigen::VectorXd translations(const Eigen::VectorXd& q) {
  Eigen::VectorXd t(q.size() / 2);
  for (Eigen::Index n = 0; n < q.size() / 6; ++n) t.segment<3>(3 * n) = q.segment<3>(6 * n);
  return t;
}

struct SmallBeam {
  core::Specimen specimen;
  core::MesoStructure band;
  core::BeamHexMesh mesh;
  std::unique_ptr<CoupledBeamModel> model;
  std::vector<PrescribedDof> supports;

  SmallBeam() {
    specimen = test::tinyBeam(0.03, 0.008, 0.01);
    core::PlacementOptions o;
    o.dMin = 0.004;
    o.dMax = 0.008;
    o.nodeSpacing = 0.004;
    o.interfaceSpacing = 0.005;
    o.interfaceSubdivision = 2;  // hanging interface particles, whose volumes go to the FE nodes they follow
    o.seed = 5;
    band = core::buildMesoStructure(specimen, o);
    mesh = core::buildBeamHexMesh(specimen, band.placement, 0.005);
    model = std::make_unique<CoupledBeamModel>(band, mesh, test::calibratedConstants(), test::kFeModulus, test::kFePoissonRatio);
    supports = threePointBendSupports(*model, mesh);
  }
};

std::vector<Eigen::VectorXd> solve(const StiffnessModel& model, const std::vector<PrescribedDof>& bc,
                                   const std::vector<RigidMaster>& masters, const Eigen::VectorXd& load, MPI_Comm comm,
                                   LinearSolverChoice choice, DofLayout** layoutOut = nullptr) {
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  static std::unique_ptr<DofLayout> keep;
  keep = std::make_unique<DofLayout>(model, bc, masters, ranks);
  LinearSystem system(model, *keep, {choice, 1e-11, 5000}, comm);
  system.assemble(model);
  std::vector<Eigen::VectorXd> q;
  const LinearSolveReport r = system.solve({keep->pad(load)}, {1.0}, q);
  EXPECT_TRUE(r.converged);
  if (layoutOut) *layoutOut = keep.get();
  return q;
}

}  // namespace

TEST(BeamLoading, NodeVolumesSumToTheBeam) {
  const SmallBeam b;
  const std::vector<double> v = b.model->nodeVolumes();
  const double sum = std::accumulate(v.begin(), v.end(), 0.0);
  const double beam = b.specimen.totalLength() * b.specimen.depth * b.specimen.thickness;
  EXPECT_NEAR(sum / beam, 1.0, 1e-9);
  for (double x : v) EXPECT_GE(x, 0.0);
  // The interface particles between FE nodes carry nothing themselves (their cells are summed into
  // the FE nodes), those at FE nodes their cell and hex8 shares.
  std::size_t hanging = 0, atNodes = 0;
  for (std::size_t i = 0; i < b.band.generators.size(); ++i)
    if (b.band.generators.kinds[i] == core::GeneratorKind::InterfaceNode) (v[i] == 0 ? hanging : atNodes) += 1;
  EXPECT_EQ(atNodes, 2 * static_cast<std::size_t>(b.band.placement.interfaceGrid[0] * b.band.placement.interfaceGrid[1]));
  EXPECT_EQ(hanging + atNodes, b.band.generators.count(core::GeneratorKind::InterfaceNode));
  EXPECT_GT(hanging, atNodes);
}

TEST(BeamLoading, SupportsCarryTheSelfWeight) {
  const SmallBeam b;
  const double density = 2400;
  const Eigen::VectorXd g = selfWeight(*b.model, density);
  const ElasticSolution s = solveElastic(*b.model, b.supports, LinearSolverChoice::CgMueLu, 1e-11, MPI_COMM_WORLD, g);
  ASSERT_TRUE(s.converged);
  // Reactions: internal forces at the support DOFs (the rest is in equilibrium with the load).
  const Eigen::VectorXd f = b.model->internalForces(s.dofs);
  double reaction = 0;  // what the supports exert: K q - f at their DOFs
  for (const auto& p : b.supports)
    if (p.dof == 1) reaction += f[6 * p.particle + 1] - g[6 * p.particle + 1];
  const double weight = density * 9.81 * b.specimen.totalLength() * b.specimen.depth * b.specimen.thickness;
  EXPECT_NEAR(reaction / weight, 1.0, 1e-7);
  const int bottom = midspanSurfaceNodes(b.band, 0.003, false).front();
  EXPECT_LT(s.dofs[6 * bottom + 1], 0.0) << "bottom node " << bottom << " at x = " << b.band.generators.positions[static_cast<std::size_t>(bottom)][0];  // it sags
}

TEST(BeamLoading, PlateForceIsTheReactionOfThePrescribedPlateDisplacement) {
  const SmallBeam b;
  const RigidMaster plate = loadingPlate(b.band, 0.004);
  ASSERT_GE(plate.slaves.size(), 2u);
  const double force = -1000;  // N, downwards on the plate
  DofLayout* layout = nullptr;
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * b.model->nodeCount()));
  std::vector<Eigen::VectorXd> q = solve(*b.model, b.supports, {plate}, f, MPI_COMM_WORLD, LinearSolverChoice::CgMueLu, &layout);
  // The load goes on the master: a system vector with the force at the master's u_y.
  Eigen::VectorXd load = Eigen::VectorXd::Zero(layout->equationCount());
  load[6 * layout->masterNode(0) + 1] = force;
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  LinearSystem system(*b.model, *layout, {LinearSolverChoice::CgMueLu, 1e-11, 5000}, MPI_COMM_WORLD);
  system.assemble(*b.model);
  ASSERT_TRUE(system.solve({load}, {1.0}, q).converged);
  const double up = q[0][6 * layout->masterNode(0) + 1];
  ASSERT_LT(up, 0.0);
  for (int s : plate.slaves) EXPECT_DOUBLE_EQ(q[0][6 * s + 1], up);
  // Equilibrium of the plate: the slaves' internal forces, folded into the master's equation, are the load.
  const Eigen::Index n6 = static_cast<Eigen::Index>(6 * b.model->nodeCount());
  const Eigen::VectorXd folded = layout->toEquations(layout->pad(b.model->internalForces(q[0].head(n6))));
  EXPECT_NEAR(folded[layout->row(layout->masterNode(0), 1)] / force, 1.0, 1e-7);

  // The same displacement prescribed on each plate node: the reactions sum to the force.
  std::vector<PrescribedDof> bc = b.supports;
  for (int s : plate.slaves) bc.push_back({s, 1, up});
  const ElasticSolution prescribed = solveElastic(*b.model, bc, LinearSolverChoice::CgMueLu, 1e-11, MPI_COMM_WORLD);
  const Eigen::VectorXd fi = b.model->internalForces(prescribed.dofs);
  double reaction = 0;
  for (int s : plate.slaves) reaction += fi[6 * s + 1];
  EXPECT_NEAR(reaction / force, 1.0, 1e-7);
  const Eigen::VectorXd head = q[0].head(prescribed.dofs.size());
  EXPECT_LT((translations(head) - translations(prescribed.dofs)).norm() / translations(prescribed.dofs).norm(), 1e-7);

  // Serial direct solve of the plate problem: distributed iterative = serial direct.
  DofLayout serialLayout(*b.model, b.supports, {plate}, 1);
  LinearSystem serial(*b.model, serialLayout, {LinearSolverChoice::DirectKlu2, 0, 0}, MPI_COMM_SELF);
  serial.assemble(*b.model);
  std::vector<Eigen::VectorXd> qs;
  serial.solve({load}, {1.0}, qs);
  EXPECT_LT((translations(qs[0]) - translations(q[0])).norm() / translations(qs[0]).norm(), 1e-8);
}

TEST(BeamLoading, BadPlateAndSlaveInputsAreRejected) {
  const SmallBeam b;
  EXPECT_THROW(loadingPlate(b.band, 1e-9), std::invalid_argument);
  const RigidMaster plate = loadingPlate(b.band, 0.004);
  std::vector<PrescribedDof> bc = b.supports;
  bc.push_back({plate.slaves.front(), 1, 0.0});
  EXPECT_THROW(DofLayout(*b.model, bc, {plate}, 1), std::invalid_argument);
  EXPECT_THROW(DofLayout(*b.model, b.supports, {plate, plate}, 1), std::invalid_argument);
}
