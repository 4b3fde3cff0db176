#include "run_job.hpp"

#include "mesofrac/run/fracture_run.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "output_files.hpp"
#include "progress_log.hpp"

namespace mesofrac::app {

int runRunJob(const Teuchos::ParameterList& effective, const std::string& inputText, const MpiContext& mpi, std::ostream& log,
              const std::string& restartFrom) {
  const run::RunInput input = run::runInputFromParameters(effective);
  ProgressLog progress(input.settings, mpi, log);
  run::RunOptions options;
  options.writeFiles = true;
  options.restartFrom = restartFrom;
  options.inputText = inputText;
  options.observer = &progress;
  const coupling::FractureRunResult result = run::runFracture(effective, input, mpi.comm, options);
  const std::string& file = input.output.file;
  if (mpi.root()) {
    log << "mesofrac run: wrote " << file << " and " << fileStem(file) << ".xdmf\n";
    if (input.output.plot) deferPlot(file, fileStem(file) + "_load.png", input.output.plotSliceZ, log);
  }
  if (result.status == coupling::RunStatus::Stopped) {
    if (mpi.root()) log << "mesofrac: the run stopped early: " << result.reason << "\n";
    return 1;
  }
  return 0;
}

}  // namespace mesofrac::app
