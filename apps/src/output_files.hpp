#pragma once
// Helpers shared by the jobs that write result files.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/run/output_spec.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

using run::OutputSpec;
using run::outputFromParameters;
using run::fileStem;

/// Throws input::InputError at `keyPath` (on every rank) when the directory of `file` is not writable.
void requireWritableDirectory(const std::string& file, const std::string& keyPath, const MpiContext& mpi);
/// Plots `result` into `png` with the plot script after MPI_Finalize (exit status 3 if it fails).
void deferPlot(const std::string& result, const std::string& png, double z, std::ostream& log);

}  // namespace mesofrac::app
