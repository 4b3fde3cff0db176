#pragma once
// A run summary as a small HDF5 file (DIRECTORY/items/NAME.summary.h5), written atomically: a
// summary that exists is complete, which is how a resumed study knows an item is done.
#include <string>

#include "mesofrac/study/run_summary.hpp"

namespace mesofrac::study {

void writeSummary(const std::string& fileName, const RunSummary& summary);
/// Throws io::Hdf5Error (or std::runtime_error for another format) when it is not a summary.
RunSummary readSummary(const std::string& fileName);

}  // namespace mesofrac::study
