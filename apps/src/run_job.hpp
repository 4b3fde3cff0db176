#pragma once
// The `run` job: a three-point-bend beam from self-weight through the peak to the softening tail
// (EVSB 2015 section 4): meso-structure, coupled model with the CSL law, path following under
// CMOD, displacement or load control, one progress line per step, result HDF5 + XDMF (+ PNGs).
#include <Teuchos_ParameterList.hpp>
#include <ostream>
#include <string>

#include "mpi_context.hpp"
#include "run_parameters.hpp"

namespace mesofrac::app {

/// 0 when the run reached its end (stop fraction, maximum control or steps); 1 when it could not
/// go on (its results so far are written and the reason is printed). With `restartFrom` (a
/// checkpoint of the same input) the run continues from that checkpoint.
int runRunJob(const RunJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log,
              const std::string& restartFrom = "");

}  // namespace mesofrac::app
