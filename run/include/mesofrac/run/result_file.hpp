#pragma once
// What a `run` leaves behind: the history of every accepted step and the saved states, written
// to one HDF5 file (layout in README.md, "Result files") with an XDMF file that shows the
// contacts coloured by the last saved damage. Written atomically: a crash leaves the previous
// complete file or none.
#include <Teuchos_ParameterList.hpp>
#include <cstdint>
#include <string>
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/fracture_history.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"

namespace mesofrac::run {

using coupling::FractureRunResult;
using coupling::HistoryRow;
using coupling::SavedState;

/// Writes `file` and its XDMF (rank 0 only).
/// `inputText`: the input file as written (stored for --restart).
void writeRunResult(const std::string& file, const Teuchos::ParameterList& effective, const core::MesoStructure& band,
                    const FractureRunResult& result, const std::string& inputText);
/// The result content (no XDMF) into an open file; returns the polygon sets for an XDMF file.
std::vector<io::XdmfPolygonSet> writeRunContent(io::Hdf5File& file, const Teuchos::ParameterList& effective,
                                                const core::MesoStructure& band, const FractureRunResult& result,
                                                const std::string& inputText);

}  // namespace mesofrac::run
