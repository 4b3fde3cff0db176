// Elastic solve of discrete prisms of growing size under uniaxial compression (EVSB 2015 grains):
// assembly and solve times and iteration counts of KLU2 (serial copy), CG + MueLu and CG + Ifpack2.
//
//   bench_elastic                          (1 rank)
//   mpirun --allow-run-as-root -np 2 bench_elastic
#include <mpi.h>

#include <cstdio>

#include "mesofrac/coupling/discrete_model.hpp"
#include "mesofrac/coupling/elastic_identification.hpp"

using namespace mesofrac;
using namespace mesofrac::coupling;

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, size = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (!rank)
    std::printf("| prism side | particles | DOFs | contacts | ranks | assembly [s] | KLU2 [s] | CG+MueLu its / [s] | CG+Ifpack2 SGS its / [s] |\n"
                "|---|---|---|---|---|---|---|---|---|\n");
  for (double side : {0.04, 0.06, 0.08, 0.12}) {
    core::Specimen s;
    s.kind = core::Specimen::Kind::Prism;
    s.length = s.depth = s.thickness = side;
    core::PlacementOptions o;  // d 2-10 mm, v_a 0.7
    const core::MesoStructure m = core::buildMesoStructure(s, o);
    const DiscreteModel model(m, ElasticConstants());
    const std::vector<PrescribedDof> bc = uniaxialCompression(m, -1e-4);
    // KLU2's fill-in on 3-D discrete models grows fast: only the smaller systems.
    const bool small = 6 * model.particleCount() <= 25000;
    const ElasticSolution direct =
        small ? solveElastic(model, bc, LinearSolverChoice::DirectKlu2, 0, MPI_COMM_WORLD) : ElasticSolution{};
    const ElasticSolution mueLu = solveElastic(model, bc, LinearSolverChoice::CgMueLu, 1e-8, MPI_COMM_WORLD);
    const ElasticSolution ifpack2 = solveElastic(model, bc, LinearSolverChoice::CgIfpack2, 1e-8, MPI_COMM_WORLD);
    if (!rank) {
      char klu[32] = "not run";
      if (small) std::snprintf(klu, sizeof klu, "%.2f", direct.solveSeconds);
      std::printf("| %.0f mm | %zu | %lld | %zu | %d | %.2f | %s | %d / %.2f | %d / %.2f |\n", side * 1e3,
                  model.particleCount(), mueLu.globalDofs, model.contacts().size(), size, mueLu.assemblySeconds, klu,
                  mueLu.iterations, mueLu.solveSeconds, ifpack2.iterations, ifpack2.solveSeconds);
    }
    std::fflush(stdout);
  }
  MPI_Finalize();
  return 0;
}
