#pragma once
// The `calibrate` job (EVSB 2015 section 3.1, inverse): E_c and alpha of the discrete model for a
// target macroscopic E and nu, identified on a prism meso-structure under uniaxial compression.
#include <Teuchos_ParameterList.hpp>
#include <ostream>

#include "mesofrac/run/mesh_parameters.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

struct CalibrateJob {
  run::MeshJob meso;  // Specimen (a prism) and Meso-Structure
  double targetYoungModulus = 36.5e9;
  double targetPoissonRatio = 0.19;
  double aggregateRatio = 3.0;
};

void declareCalibrationParameters(input::Schema& schema);
CalibrateJob calibrateJobFromParameters(const Teuchos::ParameterList& effective);
int runCalibrateJob(const CalibrateJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi,
                    std::ostream& log);

}  // namespace mesofrac::app
