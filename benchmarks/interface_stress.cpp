// Where would an unnotched coupled beam start to crack? One elastic three-point-bend solve, then, per
// contact, the load factor to its first damage r = E_0 eps / sigma_0(omega) (doc/model.md 3-3.1),
// profiled along x over the bottom layer and split into contacts that touch an interface node and
// the others. In a sound coupling r follows the bending moment (S/2 - |x|); a peak at the band
// edge x = +-w/2 is an artefact of the coupling.
//
//   interface_stress [--free] [--depth D] [--band W] [--element H] [--interface-spacing H] [--subdivision S]
//                    [--layer T] [--bin B] [--csv FILE (one row per contact)]
// Defaults: the Hoover Ce beam of benchmarks/run_Ce.yaml (D = 93 mm, w = 80 mm, slaved rotations).
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "mesofrac/core/csl_law.hpp"
#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/elastic_solver.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

namespace {
struct Profile {
  double max = 0, sum = 0;
  int count = 0;
  void add(double r) {
    max = std::max(max, r);
    sum += r;
    ++count;
  }
};
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  double depth = 0.093, band = 0.08, element = 0.005, spacing = 0.005, layer = 0.006, bin = 0.005;
  bool slaved = true;
  int subdivision = core::PlacementOptions().interfaceSubdivision;
  std::string csvPath;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() { return i + 1 < argc ? std::atof(argv[++i]) : 0.0; };
    if (a == "--free") slaved = false;
    else if (a == "--depth") depth = next();
    else if (a == "--band") band = next();
    else if (a == "--element") element = next();
    else if (a == "--interface-spacing") spacing = next();
    else if (a == "--layer") layer = next();
    else if (a == "--bin") bin = next();
    else if (a == "--subdivision") subdivision = static_cast<int>(next());
    else if (a == "--csv" && i + 1 < argc) csvPath = argv[++i];
    else {
      if (!rank) std::fprintf(stderr, "interface_stress: unknown argument %s\n", a.c_str());
      MPI_Finalize();
      return 2;
    }
  }
  // The Hoover geometry (core::hooverBeam) at any depth, unnotched, with the given band.
  core::Specimen s = core::hooverBeam("De");
  s.depth = depth;
  s.span = 2.176 * depth;
  s.overhang = 0.112 * depth;
  s.bandWidth = band;
  core::PlacementOptions placement;
  placement.interfaceSpacing = spacing;
  placement.interfaceSubdivision = subdivision;
  const core::MesoStructure meso = core::buildMesoStructure(s, placement);
  const core::BeamHexMesh mesh = core::buildBeamHexMesh(s, meso.placement, element);
  ElasticConstants constants;  // the run defaults (coupling::MaterialSettings)
  constants.matrixModulus = 29.1e9;
  constants.aggregateModulus = 3 * constants.matrixModulus;
  constants.alpha = 0.266;
  const CoupledBeamModel model(meso, mesh, constants, 36.5e9, 0.19,
                               slaved ? InterfaceRotations::Slaved : InterfaceRotations::Free);
  std::vector<PrescribedDof> bc = threePointBendSupports(model, mesh);
  for (int n : midspanSurfaceNodes(meso, 0.004, true)) bc.push_back({n, 1, -1e-5 * depth});
  const ElasticSolution u = solveElastic(model, bc, LinearSolverChoice::DirectCholesky, 0, MPI_COMM_WORLD);
  if (rank) {
    MPI_Finalize();
    return 0;
  }
  core::CslParameters csl;  // the run defaults: only the ratios matter for r's profile
  csl.alpha = constants.alpha;
  csl.fs = 3 * csl.ft;
  csl.fc = 16 * csl.ft;
  const auto& kinds = meso.generators.kinds;
  const Eigen::VectorXd q = model.withInterfaceKinematics(u.dofs);
  std::map<long, std::pair<Profile, Profile>> profile;  // bin -> (touching an interface node, others)
  double rMax = 0;
  std::FILE* csv = csvPath.empty() ? nullptr : std::fopen(csvPath.c_str(), "w");
  if (csv) std::fprintf(csv, "x,y,z,kind_i,kind_j,length,area,e0,nx,ny,nz,eN,eM,eL,r\n");
  for (std::size_t k = 0; k < model.discrete().elementCount(); ++k) {
    const Contact& c = model.discrete().contacts()[k];
    const Eigen::Vector3d centre = 0.5 * (model.nodePositions()[c.first] + model.nodePositions()[c.second]);
    const Eigen::Vector3d e = model.contactStrainAt(k, q);
    const double r = core::CslContactLaw(csl, c.kinematics.length(), c.e0).strengthIndex(e);
    rMax = std::max(rMax, r);
    if (csv) {
      const Eigen::Vector3d n = c.kinematics.rotation().row(0);
      std::fprintf(csv, "%.6g,%.6g,%.6g,%d,%d,%.6g,%.6g,%.6g,%.5f,%.5f,%.5f,%.6g,%.6g,%.6g,%.6g\n", centre.x(), centre.y(), centre.z(),
                   static_cast<int>(kinds[c.first]), static_cast<int>(kinds[c.second]), c.kinematics.length(), c.kinematics.area(), c.e0,
                   n.x(), n.y(), n.z(), e[0], e[1], e[2], r);
    }
    if (centre.y() > layer) continue;
    const bool atInterface = kinds[c.first] == core::GeneratorKind::InterfaceNode || kinds[c.second] == core::GeneratorKind::InterfaceNode;
    auto& p = profile[std::lround(std::floor(centre.x() / bin))];
    (atInterface ? p.first : p.second).add(r);
  }
  if (csv) std::fclose(csv);
  std::printf("# %s rotations, D = %.3f m, w = %.3f m, hex8 %.4f m, interface spacing %.4f m / %d, %zu contacts; bottom layer y < %.4f m\n",
              slaved ? "slaved" : "free", depth, band, element, spacing, subdivision, model.discrete().elementCount(), layer);
  std::printf("# r = load factor to first damage, scaled by the largest r of any contact (%.4g)\n", rMax);
  std::printf("# x_from[mm] x_to[mm] moment/M_max  others:count mean max  interface:count mean max\n");
  for (const auto& [b, p] : profile) {
    const double x0 = b * bin, xm = x0 + 0.5 * bin;
    std::printf("%8.1f %8.1f %6.3f   %5d %6.3f %6.3f   %5d %6.3f %6.3f\n", 1e3 * x0, 1e3 * (x0 + bin), 1 - std::abs(xm) / (0.5 * s.span),
                p.second.count, p.second.count ? p.second.sum / p.second.count / rMax : 0.0, p.second.max / rMax, p.first.count,
                p.first.count ? p.first.sum / p.first.count / rMax : 0.0, p.first.max / rMax);
  }
  MPI_Finalize();
  return 0;
}
