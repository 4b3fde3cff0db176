#pragma once
// The `run` job: wires a validated input to run::runFracture with the progress log, the result
// and checkpoint files and the plots. The analysis itself is coupling::FractureAnalysis.
#include <Teuchos_ParameterList.hpp>
#include <ostream>
#include <string>

#include "mpi_context.hpp"

namespace mesofrac::app {

/// 0 when the run reached its end (stop fraction, maximum control or steps); 1 when it could not
/// go on (its results so far are written and the reason is printed). `inputText`: the input file
/// as written (stored in the files). With `restartFrom` (a checkpoint of the same input) the run
/// continues from that checkpoint.
int runRunJob(const Teuchos::ParameterList& effective, const std::string& inputText, const MpiContext& mpi, std::ostream& log,
              const std::string& restartFrom = "");

}  // namespace mesofrac::app
