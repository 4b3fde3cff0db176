#pragma once
// Reading an input file once (rank 0), broadcasting it, and validating it against the schema of
// every mesofrac job.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/input/schema.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

/// The schema of a mesofrac input file: the root key `mesofrac`, the `Job` key and the sections
/// of every job.
const input::Schema& inputSchema();

/// Reads, broadcasts, parses and validates; returns the effective list. Throws input::InputError
/// (identically on every rank).
/// The same for text already read (every rank passes the same text).
Teuchos::ParameterList readInputText(const std::string& text, const std::string& name);
Teuchos::ParameterList readInputFile(const std::string& fileName, const MpiContext& mpi, std::string* text = nullptr);
/// The checks across keys that the job's translation makes (what `mesofrac validate` adds to the
/// schema): throws input::InputError. A study's or identification's plan reads its run inputs.
void checkJobParameters(const Teuchos::ParameterList& effective, const MpiContext& mpi);

}  // namespace mesofrac::app
