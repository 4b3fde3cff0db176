#pragma once
// The `field` job: build a field library, evaluate chosen realizations on a grid or a points
// file over the MPI ranks, write HDF5 + XDMF (+ PNG of a slice).
#include <Teuchos_ParameterList.hpp>
#include <ostream>

#include "mesofrac/run/field_parameters.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

/// Returns the process exit status (0 on success). Throws input::InputError for bad input.
int runFieldJob(const run::FieldJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log);

}  // namespace mesofrac::app
