#pragma once
// The `identify` job: wires a validated identification input to the identify library and prints
// the identified parameters.
#include <Teuchos_ParameterList.hpp>
#include <ostream>

#include "mpi_context.hpp"

namespace mesofrac::app {

/// 0 when the optimizer finished (its reason is printed), whatever the fit; input::InputError for bad input.
int runIdentifyJob(const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log);

}  // namespace mesofrac::app
