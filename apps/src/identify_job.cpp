#include "identify_job.hpp"

#include "mesofrac/identify/identification.hpp"

namespace mesofrac::app {

int runIdentifyJob(const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log) {
  const identify::IdentificationSpec spec = identify::identificationSpecFromParameters(effective);
  if (mpi.root())
    log << "identify: " << spec.parameters.size() << " parameter(s) from " << spec.ensemble.geometries.size() << " geometries x "
        << spec.ensemble.seeds.size() << " seed(s), at most " << spec.maximumEvaluations << " evaluations\n"
        << std::flush;
  const identify::IdentificationResult r = identify::runIdentification(spec, mpi.comm, log);
  if (mpi.root()) {
    log << "identify: " << r.stopReason << " after " << r.evaluations.size() << " evaluations; best (largest relative difference "
        << r.bestObjective << "):\n";
    for (std::size_t i = 0; i < r.names.size(); ++i)
      log << "  " << r.names[i] << ": " << r.best[i] << " (start " << r.start[i] << ")\n";
    log << "identify: every evaluation in " << spec.outputFile << "\n";
  }
  return 0;
}

}  // namespace mesofrac::app
