// Elastic three-point bending of the coupled Hoover beams, notch depth from the letter (a 0.3 D ... e none)
// (discrete band as in examples/hoover, hex8 elsewhere, EVSB grains): model size, assembly and solve
// times and iterations of CG + MueLu and CG + Ifpack2 (KLU2 for the smallest).
//
//   bench_coupled_beam [--mueLu-only] [Da Ca Ba Aa Ae ...]   (and with mpirun --allow-run-as-root -np 2)
// Memory: the process's peak resident set (VmHWM) after each beam, on rank 0.
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/elastic_solver.hpp"

using namespace mesofrac;

namespace {
// VmHWM of /proc/self/status: the peak resident set so far, GB.
double peakResidentGb() {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (!f) return 0;
  char line[256];
  double kb = 0;
  while (std::fgets(line, sizeof line, f))
    if (std::sscanf(line, "VmHWM: %lf kB", &kb) == 1) break;
  std::fclose(f);
  return kb / (1024.0 * 1024.0);
}
}  // namespace
using namespace mesofrac::coupling;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  std::vector<std::string> cases(argv + 1, argv + argc);
  const bool mueLuOnly = !cases.empty() && cases.front() == "--mueLu-only";
  if (mueLuOnly) cases.erase(cases.begin());
  if (cases.empty()) cases = {"Da", "Ca", "Ba"};
  std::vector<core::Specimen> specimens;  // all checked before the first (long) case runs
  for (const auto& name : cases) {
    try {
      specimens.push_back(core::hooverBeam(name.size() == 1 ? name + "e" : name));  // "B" alone: unnotched
    } catch (const std::invalid_argument& e) {
      if (!rank) std::fprintf(stderr, "bench_coupled_beam: %s\n", e.what());
      MPI_Finalize();
      return 2;
    }
  }
  ElasticConstants constants;  // calibrated (mesofrac calibrate, examples/calibrate_evsb2015.yaml)
  constants.matrixModulus = 29.1e9;
  constants.aggregateModulus = 3 * constants.matrixModulus;
  constants.alpha = 0.266;
  if (!rank)
    std::printf("| beam | particles | FE nodes | DOFs | ranks | build + assembly [s] | KLU2 [s] | CG+MueLu its / [s] | CG+Ifpack2 its / [s] | peak RSS [GB] |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n");
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const std::string& name = cases[c];
    const core::Specimen& s = specimens[c];
    const auto caseStart = std::chrono::steady_clock::now();
    const core::MesoStructure band = core::buildMesoStructure(s, core::PlacementOptions());
    const core::BeamHexMesh mesh = core::buildBeamHexMesh(s, band.placement, 0.005);
    const CoupledBeamModel model(band, mesh, constants, 36.5e9, 0.19);
    const double buildSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - caseStart).count();
    std::vector<PrescribedDof> bc = threePointBendSupports(model, mesh);
    for (int n : midspanSurfaceNodes(band, 0.0025, true)) bc.push_back({n, 1, -1e-5 * s.depth});
    const bool small = 6 * model.nodeCount() <= 25000;
    const ElasticSolution direct =
        small ? solveElastic(model, bc, LinearSolverChoice::DirectKlu2, 0, MPI_COMM_WORLD) : ElasticSolution{};
    const ElasticSolution mueLu = solveElastic(model, bc, LinearSolverChoice::CgMueLu, 1e-8, MPI_COMM_WORLD);
    const ElasticSolution ifpack2 =
        mueLuOnly ? ElasticSolution{} : solveElastic(model, bc, LinearSolverChoice::CgIfpack2, 1e-8, MPI_COMM_WORLD);
    if (!rank) {
      char klu[32] = "not run";
      if (small) std::snprintf(klu, sizeof klu, "%.2f", direct.solveSeconds);
      char ifp[48] = "not run";
      if (!mueLuOnly) std::snprintf(ifp, sizeof ifp, "%d / %.2f", ifpack2.iterations, ifpack2.solveSeconds);
      std::printf("| %s | %zu | %zu | %lld | %d | %.2f (meso + mesh + model %.1f) | %s | %d / %.2f | %s | %.2f |\n", name.c_str(),
                  band.generators.size(), model.nodeCount() - band.generators.size(), mueLu.globalDofs, size,
                  mueLu.assemblySeconds, buildSeconds, klu, mueLu.iterations, mueLu.solveSeconds, ifp, peakResidentGb());
    }
    std::fflush(stdout);
  }
  MPI_Finalize();
  return 0;
}
