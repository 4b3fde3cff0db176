#pragma once
// Elastic identification of the discrete model (EVSB 2015 section 3.1): a prism under low uniaxial
// compression between frictionless plates, an affine displacement field fitted to the grain
// translations away from the faces, and the stress from the plate reaction give E and nu. The
// inverse (calibrate) finds E_c and alpha for a target E and nu: nu depends on alpha only (E_a/E_c
// fixed), and E scales with E_c.
#include <mpi.h>

#include "mesofrac/coupling/discrete_model.hpp"
#include "mesofrac/coupling/elastic_solver.hpp"

namespace mesofrac::coupling {

struct ElasticIdentification {
  double youngModulus = 0;    // Pa, stress / fitted inner strain
  double poissonRatio = 0;
  double innerStrainRatio = 0;  // fitted inner strain / applied strain
  double fitResidual = 0;       // relative residual of the affine fit
  int grainsFitted = 0;
  double seconds = 0;
};

/// Frictionless plates on a prism: bottom-face nodes u_y = 0, top-face nodes u_y = strain * height,
/// and u_x = u_z = 0 at one bottom node, u_z = 0 at another (no rigid motion left).
std::vector<PrescribedDof> uniaxialCompression(const core::MesoStructure& prism, double strain);

/// The meso-structure must be a prism. Throws std::invalid_argument otherwise.
ElasticIdentification identifyElasticConstants(const core::MesoStructure& prism, const ElasticConstants& constants,
                                               MPI_Comm comm, LinearSolverChoice solver = LinearSolverChoice::CgMueLu);

struct ElasticCalibration {
  ElasticConstants constants;        // E_c, E_a = ratio * E_c, alpha
  ElasticIdentification achieved;    // what they give
  int evaluations = 0;
};

/// E_c and alpha (E_a = aggregateRatio E_c) for the target macroscopic E and nu, by bisection on
/// alpha in [0.02, 1.5] to |nu - target| <= 1e-4 and a final scaling of E_c. Throws
/// std::invalid_argument when the target nu lies outside what alpha in that range can give.
ElasticCalibration calibrateElasticConstants(const core::MesoStructure& prism, double targetYoungModulus,
                                             double targetPoissonRatio, double aggregateRatio, MPI_Comm comm);

}  // namespace mesofrac::coupling
