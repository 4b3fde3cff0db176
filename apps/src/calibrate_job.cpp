#include "calibrate_job.hpp"

#include <iomanip>

#include "mesofrac/coupling/elastic_identification.hpp"
#include "mesofrac/input/input_error.hpp"

namespace mesofrac::app {

void declareCalibrationParameters(input::Schema& schema) {
  Teuchos::ParameterList& c = schema.root().sublist("Calibration", false, "Targets of `mesofrac calibrate`");
  input::Schema::declare(c, "Target Young Modulus", 36.5e9, "macroscopic E to reach (EVSB 2015: 36.5 GPa), Pa",
                         input::positiveReal());
  input::Schema::declare(c, "Target Poisson Ratio", 0.19, "macroscopic nu to reach (EVSB 2015: 0.19)",
                         input::realInRange(-1, false, 0.5, false));
  input::Schema::declare(c, "Aggregate To Matrix Modulus Ratio", 3.0, "E_a / E_c, kept fixed (EVSB 2015: 3)",
                         input::positiveReal());
}

CalibrateJob calibrateJobFromParameters(const Teuchos::ParameterList& p) {
  CalibrateJob job;
  job.meso = run::meshJobFromParameters(p);
  if (job.meso.specimen.kind != core::Specimen::Kind::Prism)
    throw input::InputError(p.name() + "/Specimen/Type", "'Three-Point Bend Beam'",
                            "calibration is done on a prism: set Type: Prism");
  const auto& c = p.sublist("Calibration");
  job.targetYoungModulus = c.get<double>("Target Young Modulus");
  job.targetPoissonRatio = c.get<double>("Target Poisson Ratio");
  job.aggregateRatio = c.get<double>("Aggregate To Matrix Modulus Ratio");
  return job;
}

int runCalibrateJob(const CalibrateJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi,
                    std::ostream& log) {
  const core::MesoStructure meso = core::buildMesoStructure(job.meso.specimen, job.meso.placement);
  coupling::ElasticCalibration c;
  try {
    c = coupling::calibrateElasticConstants(meso, job.targetYoungModulus, job.targetPoissonRatio, job.aggregateRatio,
                                            mpi.comm);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(effective.name() + "/Calibration/Target Poisson Ratio",
                            std::to_string(job.targetPoissonRatio), e.what());
  }
  if (mpi.root()) {
    log << std::setprecision(5) << "mesofrac calibrate: prism " << job.meso.specimen.length << " x "
        << job.meso.specimen.depth << " x " << job.meso.specimen.thickness << " m, " << meso.placement.summary() << "\n"
        << "mesofrac calibrate: E_c = " << c.constants.matrixModulus << " Pa, E_a = " << c.constants.aggregateModulus
        << " Pa, alpha = " << c.constants.alpha << "\n"
        << "mesofrac calibrate: they give E = " << c.achieved.youngModulus << " Pa, nu = " << c.achieved.poissonRatio
        << " (targets " << job.targetYoungModulus << ", " << job.targetPoissonRatio << "; " << c.evaluations
        << " elastic solves, affine-fit residual " << c.achieved.fitResidual << ")\n";
  }
  return 0;
}

}  // namespace mesofrac::app
