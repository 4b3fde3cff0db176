#pragma once
// Reading an input file the way the study and the identification read theirs: rank 0 reads, every
// rank gets the text, and a file that cannot be opened is the same input::InputError on every rank.
#include <mpi.h>

#include <string>

namespace mesofrac::study {

/// The text of `file` on every rank of `comm`; input::InputError at `keyPath` when it cannot be opened.
std::string readInputText(const std::string& file, const std::string& keyPath, MPI_Comm comm);

}  // namespace mesofrac::study
