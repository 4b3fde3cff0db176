#pragma once
// The `study` job: wires a validated study input to the study library (plan, run, statistics).
//   mesofrac study FILE.yaml              run every item not done yet, then the statistics
//   mesofrac study FILE.yaml --list       print the items (index, name, geometry, seed, library, realization,
//                                         cost, state: done, interrupted at a checkpoint's step, or to run)
//   mesofrac study FILE.yaml --item N     run item N alone on all ranks (a scheduler's array job)
//   mesofrac study FILE.yaml --aggregate  the statistics of the summaries there are
#include <Teuchos_ParameterList.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "mpi_context.hpp"

namespace mesofrac::app {

/// 0 when every run it ran could be done (completed or stopped), 1 when one failed (recorded in its
/// summary). Bad input (study, base inputs, libraries, flags): input::InputError before any run.
int runStudyJob(const Teuchos::ParameterList& effective, const std::vector<std::string>& flags, const MpiContext& mpi,
                std::ostream& log);

}  // namespace mesofrac::app
