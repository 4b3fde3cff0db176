#pragma once
// The meso-structure part of a result file (specimen sizes, generators, contacts and boundary
// faces with their polygons, placement report), shared by the `mesh` and `run` jobs.
#include <string>
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"

namespace mesofrac::run {

std::string specimenKindName(core::Specimen::Kind kind);

/// Writes /specimen, /generators, /facets and /boundary_faces; returns the two polygon sets
/// ("contacts", "boundary faces") for the XDMF file.
std::vector<io::XdmfPolygonSet> writeMesoStructure(io::Hdf5File& file, const core::MesoStructure& m);

}  // namespace mesofrac::run
