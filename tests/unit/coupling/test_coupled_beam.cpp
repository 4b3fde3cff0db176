// An elastic three-point-bend beam: discrete band + hex8 region joined through the auxiliary
// particles, against the same beam entirely discrete and against Timoshenko beam theory.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/elastic_solver.hpp"
#include "mesofrac/core/csl_law.hpp"
#include "tiny_beam.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {
constexpr double kDepth = 0.04, kThickness = 0.04, kSpan = 0.08704, kOverhang = 0.01, kDeflection = -2e-6;
using test::calibratedConstants;
using test::kFeModulus;
using test::kFePoissonRatio;

core::Specimen beam(double band) {
  core::Specimen s;
  s.depth = kDepth;
  s.thickness = kThickness;
  s.span = kSpan;
  s.overhang = kOverhang;
  s.bandWidth = band;
  return s;
}

core::PlacementOptions grains() {
  core::PlacementOptions o;
  o.dMin = 0.003;
  o.dMax = 0.008;
  o.nodeSpacing = 0.003;
  o.interfaceSpacing = 0.005;
  o.seed = 2;
  return o;
}

// Loads the top of the beam by a prescribed deflection of the surface nodes with |x| < 2.5 mm and
// returns the stiffness P / delta, with P their reaction and delta the mean deflection of the
// bottom nodes with |x| < 2.5 mm (which leaves out the local indentation under the load).
double stiffness(const StiffnessModel& model, const std::vector<PrescribedDof>& supports,
                 const std::vector<int>& loaded, const std::vector<int>& bottom, MPI_Comm comm,
                 ElasticSolution* out = nullptr) {
  std::vector<PrescribedDof> bc = supports;
  for (int n : loaded) bc.push_back({n, 1, kDeflection});
  const ElasticSolution s = solveElastic(model, bc, LinearSolverChoice::CgMueLu, 1e-10, comm);
  EXPECT_TRUE(s.converged);
  const Eigen::VectorXd f = model.internalForces(s.dofs);
  double p = 0;
  for (int n : loaded) p += f[6 * n + 1];
  double deflection = 0;
  for (int n : bottom) deflection += s.dofs[6 * n + 1] / static_cast<double>(bottom.size());
  if (out) *out = s;
  return p / deflection;
}

}  // namespace

TEST(CoupledBeam, DeflectsLikeTheAllDiscreteBeamAndTimoshenko) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  // Coupled: a 40 mm band, hex8 elsewhere; supports on the FE support lines (u_y = 0; u_x = 0 on
  // the left line; u_z = 0 at one node of each line).
  const core::Specimen coupledBeam = beam(0.04);
  const core::MesoStructure band = core::buildMesoStructure(coupledBeam, grains());
  const core::BeamHexMesh mesh = core::buildBeamHexMesh(coupledBeam, band.placement, 0.005);
  const CoupledBeamModel coupled(band, mesh, calibratedConstants(), kFeModulus, kFePoissonRatio);
  const std::vector<PrescribedDof> supports = threePointBendSupports(coupled, mesh);
  const std::vector<int> loaded = midspanSurfaceNodes(band, 0.0025, true), bottom = midspanSurfaceNodes(band, 0.0025, false);
  ASSERT_GT(loaded.size(), 3u);
  ASSERT_GT(bottom.size(), 3u);
  ElasticSolution coupledSolution;
  const double kCoupled = stiffness(coupled, supports, loaded, bottom, MPI_COMM_WORLD, &coupledSolution);
  // The same on one rank, serial: the distributed assembly of the coupled model is exact.
  ElasticSolution serialSolution;
  stiffness(coupled, supports, loaded, bottom, MPI_COMM_SELF, &serialSolution);
  EXPECT_LT((coupledSolution.dofs - serialSolution.dofs).norm() / serialSolution.dofs.norm(), 1e-7);

  // All discrete: the band is the whole beam; supports on the bottom surface nodes within 1.5 mm
  // of x = +-S/2.
  const core::Specimen discreteBeam = beam(kSpan + 2 * kOverhang);
  const core::MesoStructure all = core::buildMesoStructure(discreteBeam, grains());
  const DiscreteModel discrete(all, calibratedConstants());
  std::vector<PrescribedDof> discreteSupports;
  int left = -1, right = -1;
  for (std::size_t i = 0; i < all.generators.size(); ++i) {
    const auto& p = all.generators.positions[i];
    if (all.generators.kinds[i] == core::GeneratorKind::Grain || p[1] > 1e-6) continue;
    for (int side = 0; side < 2; ++side)
      if (std::fabs(p[0] - (side ? 0.5 : -0.5) * kSpan) < 0.0015) {
        discreteSupports.push_back({static_cast<int>(i), 1, 0.0});
        if (side == 0) {
          discreteSupports.push_back({static_cast<int>(i), 0, 0.0});
          left = static_cast<int>(i);
        } else {
          right = static_cast<int>(i);
        }
      }
  }
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  discreteSupports.push_back({left, 2, 0.0});
  discreteSupports.push_back({right, 2, 0.0});
  const double kDiscrete = stiffness(discrete, discreteSupports, midspanSurfaceNodes(all, 0.0025, true), midspanSurfaceNodes(all, 0.0025, false), MPI_COMM_WORLD);

  // Timoshenko, midspan load: delta = P S^3 / (48 E I) + P S / (4 kappa G A).
  const double e = kFeModulus, g = e / (2 * (1 + kFePoissonRatio)), i = kThickness * std::pow(kDepth, 3) / 12, a = kThickness * kDepth;
  const double kTimoshenko = 1 / (std::pow(kSpan, 3) / (48 * e * i) + kSpan / (4 * 5.0 / 6.0 * g * a));
  if (rank == 0)
    std::printf("3-point-bend stiffness [MN/m]: coupled %.1f, all discrete %.1f, Timoshenko %.1f (%lld and %zu DOFs)\n",
                kCoupled / 1e6, kDiscrete / 1e6, kTimoshenko / 1e6, coupledSolution.globalDofs, 6 * discrete.nodeCount());
  // Measured here: coupled / discrete = 1.16 with the slaved rotations and the interface
  // particles between the FE nodes (1.15 with them at the FE nodes only, 1.08 with free rotations;
  // different grains, and the hex8 region is stiffer than the zero-radius surface layer of the
  // discrete ends); coupled / Timoshenko = 0.84: at S/D = 2.2
  // the beam is short and the support and load line indentations, which Timoshenko ignores, are
  // large. The tolerances leave room for other seeds.
  EXPECT_NEAR(kCoupled / kDiscrete, 1.0, 0.2);
  EXPECT_NEAR(kCoupled / kTimoshenko, 1.0, 0.35);
  EXPECT_LT(kCoupled, kTimoshenko);
}

namespace {
// The strength index of every contact of an elastic solution (CslContactLaw::strengthIndex), with
// the interface kinematics as the model defines them.
std::vector<double> strengthIndices(const CoupledBeamModel& model, const Eigen::VectorXd& q, double alpha) {
  core::CslParameters csl;
  csl.alpha = alpha;
  std::vector<double> index;
  for (std::size_t k = 0; k < model.contactCount(); ++k) {
    const Contact& c = model.discrete().contacts()[k];
    const Eigen::Vector3d e = model.contactStrainAt(k, q);
    EXPECT_LT((e - model.contactStrain(k, model.elementDofs(q, model.elementNodes(k)))).norm(), 1e-12 * e.norm() + 1e-30);
    index.push_back(core::CslContactLaw(csl, c.kinematics.length(), c.e0).strengthIndex(e));
  }
  return index;
}
}  // namespace

// The mean of e_N / (n_x^2 eps_b) over a set of contacts, eps_b = (S/2 - |x|)(D/2 - y) the shape of
// the bending strain: contacts along x (n_x^2 > 0.5) in the outer thirds of the depth.
struct StrainConcentration {
  double sum = 0;
  int count = 0;
  void add(const Contact& c, const Eigen::Vector3d& e, const Eigen::Vector3d& centre, double span, double depth) {
    const double nx2 = std::pow(c.kinematics.rotation()(0, 0), 2), arm = 0.5 * depth - centre.y();
    if (nx2 < 0.5 || std::fabs(arm) < depth / 6) return;
    sum += e[0] / (nx2 * (0.5 * span - std::fabs(centre.x())) * arm);
    ++count;
  }
  double mean() const { return sum / count; }
};

// The coarse unnotched beam of tests/app/run_gauge.yaml (grains 6-10 mm, 8 mm interface grid, 50 mm
// band), elastic. The contacts touching the interface particles, where the bending moment is 0.43
// of the mid-span moment, must stay well below the most stressed contacts near mid-span, and
// their normal strains must follow the bending strain as those of the grain contacts do. Two
// defects broke this: free interface rotations (long struts from the interface particles to the
// bottom surface nodes took 2.5x the beam-theory stress), and particles at the FE nodes only, where
// grain cells reach part of the interface plane uncoupled and the contacts that do couple strain
// about twice as much (Hoover Ce cracked there, benchmarks/interface_stress).
TEST(CoupledBeam, InterfaceContactsAreNotTheMostStressedInBending) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  core::Specimen specimen = beam(0.05);
  specimen.overhang = 0.00448;
  struct Variant {
    const char* name;
    InterfaceRotations rotations;
    int subdivision;
  };
  for (const Variant v : {Variant{"slaved, subdivision 2 (default)", InterfaceRotations::Slaved, 2},
                          Variant{"slaved, subdivision 1", InterfaceRotations::Slaved, 1},
                          Variant{"free, subdivision 1", InterfaceRotations::Free, 1}}) {
    core::PlacementOptions grains;  // the EVSB grains (2-10 mm), 2 mm surface nodes, 5 mm FE faces
    grains.seed = 3;
    grains.interfaceSubdivision = v.subdivision;
    const core::MesoStructure band = core::buildMesoStructure(specimen, grains);
    const core::BeamHexMesh mesh = core::buildBeamHexMesh(specimen, band.placement, 0.005);
    const CoupledBeamModel model(band, mesh, calibratedConstants(), kFeModulus, kFePoissonRatio, v.rotations);
    ElasticSolution solution;
    stiffness(model, threePointBendSupports(model, mesh), midspanSurfaceNodes(band, 0.004, true),
              midspanSurfaceNodes(band, 0.004, false), MPI_COMM_WORLD, &solution);
    const std::vector<double> index = strengthIndices(model, solution.dofs, calibratedConstants().alpha);
    std::size_t largest = 0;
    for (std::size_t k = 0; k < model.contactCount(); ++k) largest = std::max(largest, model.elementNodes(k).size());
    // A tied end brings the FE nodes it follows: at an FE node that node and up to 5 neighbours
    // (at a corner the hex8 rotation involves only the corner and its 3 edge neighbours); between
    // FE nodes on a hex8 edge, the 12 nodes of the two hex8 that share it.
    EXPECT_LE(largest, v.rotations == InterfaceRotations::Free ? 2u : v.subdivision == 1 ? 8u : 13u) << v.name;
    if (v.rotations == InterfaceRotations::Slaved) EXPECT_GT(largest, 2u) << v.name;
    double interfaceWorst = 0, midspanWorst = 0;
    StrainConcentration atInterface, inGrains;
    for (std::size_t k = 0; k < index.size(); ++k) {
      const Contact& c = model.discrete().contacts()[k];
      const auto kindOf = [&](int n) { return band.generators.kinds[static_cast<std::size_t>(n)]; };
      const Eigen::Vector3d centre = 0.5 * (model.nodePositions()[static_cast<std::size_t>(c.first)] + model.nodePositions()[static_cast<std::size_t>(c.second)]);
      const Eigen::Vector3d e = model.contactStrainAt(k, solution.dofs);
      if (kindOf(c.first) == core::GeneratorKind::InterfaceNode || kindOf(c.second) == core::GeneratorKind::InterfaceNode) {
        interfaceWorst = std::max(interfaceWorst, index[k]);
        atInterface.add(c, e, centre, specimen.span, specimen.depth);
      } else if (kindOf(c.first) == core::GeneratorKind::Grain && kindOf(c.second) == core::GeneratorKind::Grain) {
        inGrains.add(c, e, centre, specimen.span, specimen.depth);
      }
      if (std::fabs(centre.x()) < 0.01) midspanWorst = std::max(midspanWorst, index[k]);
    }
    const double worstRatio = interfaceWorst / midspanWorst, strainRatio = atInterface.mean() / inGrains.mean();
    if (rank == 0)
      std::printf("%s: worst strength index at the interface / within 10 mm of mid-span = %.2f; interface / grain "
                  "contacts' normal strain per bending strain = %.2f (%d and %d contacts)\n",
                  v.name, worstRatio, strainRatio, atInterface.count, inGrains.count);
    ASSERT_GT(atInterface.count, 20);
    ASSERT_GT(inGrains.count, 30);  // coarse grains: 43 here
    // Measured: default 0.43 (beam theory: 0.43) and 1.22; slaved at the FE nodes only 0.91 and
    // 2.20; free 1.48 and 2.19. The tests tell each defect from the default.
    if (v.rotations == InterfaceRotations::Free) {
      EXPECT_GT(worstRatio, 1.2);
    } else if (v.subdivision == 1) {
      EXPECT_GT(strainRatio, 1.8);
    } else {
      EXPECT_LT(worstRatio, 0.6);
      EXPECT_LT(strainRatio, 1.5);
    }
  }
}

// The hex8 far field graded along x (Finite Elements/Grading Ratio): a slender beam (S = 4 D) with a
// narrow band, whose FE blocks are long, against the same beam with a uniform mesh of half the size
// (the fine reference) and the uniform default. The deflection is measured from a yoke on the neutral
// axis above the supports, as in a test, because the settlement under a line support grows without
// bound as the mesh is refined (a line load's singularity) and is not what the far field should get
// right. With the incompatible-mode hex8 (Finite Elements/Incompatible Modes). Measured here: uniform 5 mm +0.29 %, graded (1.3, 20 mm) +0.73 %
// against the fine mesh; the stated tolerances are 0.5 % and 1 %. On Hoover Ca and Ba the CMOD
// compliance of the graded mesh is within 0.10 % and 0.07 % of the uniform one (doc/performance.md).
TEST(CoupledBeam, GradedFarFieldKeepsTheStiffnessOfAFineUniformMesh) {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  core::Specimen s = beam(0.02);
  s.span = 4 * kDepth;
  s.overhang = 0.02;
  const core::MesoStructure band = core::buildMesoStructure(s, grains());
  const std::vector<int> loaded = midspanSurfaceNodes(band, 0.0025, true), bottom = midspanSurfaceNodes(band, 0.0025, false);
  auto yokeStiffness = [&](double size, core::HexGrading grading, std::size_t& elements) {
    const core::BeamHexMesh mesh = core::buildBeamHexMesh(s, band.placement, size, grading);
    elements = mesh.elements.size();
    const CoupledBeamModel model(band, mesh, calibratedConstants(), kFeModulus, kFePoissonRatio, InterfaceRotations::Slaved, true);
    std::vector<int> yoke;  // FE nodes on the support planes at mid-depth
    for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
      if (std::fabs(std::fabs(mesh.nodes[n][0]) - 0.5 * s.span) < 1e-12 && std::fabs(mesh.nodes[n][1] - 0.5 * kDepth) < 1e-9)
        yoke.push_back(model.modelNodeOfMeshNode(static_cast<int>(n)));
    EXPECT_GT(yoke.size(), 3u);
    ElasticSolution solution;
    const double k = stiffness(model, threePointBendSupports(model, mesh), loaded, bottom, MPI_COMM_WORLD, &solution);
    double mid = 0, ends = 0;
    for (int n : bottom) mid += solution.dofs[6 * n + 1] / static_cast<double>(bottom.size());
    for (int n : yoke) ends += solution.dofs[6 * n + 1] / static_cast<double>(yoke.size());
    return k * mid / (mid - ends);  // P / (delta_mid - delta_yoke)
  };
  std::size_t fineElements = 0, uniformElements = 0, gradedElements = 0;
  const double fine = yokeStiffness(0.0025, {}, fineElements);
  const double uniform = yokeStiffness(0.005, {}, uniformElements);
  const double graded = yokeStiffness(0.005, {1.3, 0.02}, gradedElements);
  if (rank == 0)
    std::printf("graded far field: yoke stiffness / fine reference: uniform 5 mm %.5f (%zu hex8), graded %.5f (%zu hex8; fine %zu)\n",
                uniform / fine, uniformElements, graded / fine, gradedElements, fineElements);
  EXPECT_LT(gradedElements, uniformElements * 2 / 3);
  EXPECT_NEAR(graded / fine, 1.0, 1e-2);
  EXPECT_NEAR(uniform / fine, 1.0, 5e-3);
}
