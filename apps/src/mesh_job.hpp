#pragma once
// The `mesh` job: specimen meso-structure (grains, nodes, mirrored power tessellation, facets)
// written to HDF5 + XDMF (+ PNG of a slice), with the counts printed.
#include <Teuchos_ParameterList.hpp>
#include <ostream>

#include "mesofrac/run/mesh_parameters.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

int runMeshJob(const run::MeshJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log);

}  // namespace mesofrac::app
