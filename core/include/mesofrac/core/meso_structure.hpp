#pragma once
// The geometry pipeline of EVSB 2015 section 2.1: specimen -> generators (nodes, Fuller grains) ->
// mirrored power tessellation -> contacts (facets) and cells. Notch: zero-width construction at
// x = 0 (doc/model.md 1.4): every contact whose connecting segment crosses the notch
// surface {x = 0, y < a0} is removed. No generator lies in the notch slot (|x| < max(w_n/2, d_min/4),
// y < a0), so a slot of width w_n is represented by two free faces; the cells still tile the slot
// volume (w_n << d_max). Contacts between two interface nodes are removed: the finite elements
// represent that material (doc/model.md 5).
#include <vector>

#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/geometry/power_tessellation.hpp"

namespace mesofrac::core {

using Facet = geometry::PowerFacet;

struct MesoStructure {
  Specimen specimen;
  GeneratorSet generators;
  std::vector<Facet> facets;            // contacts
  std::vector<Facet> boundaryFaces;     // cell faces on the discrete region's surface
  std::vector<double> cellVolumes;      // per generator
  std::size_t removedNotchContacts = 0;
  std::size_t removedInterfaceContacts = 0;
  PlacementReport placement;
};

/// Runs the pipeline. Throws std::invalid_argument for bad input and std::runtime_error when a
/// generator gets an empty cell.
MesoStructure buildMesoStructure(const Specimen& specimen, const PlacementOptions& options);

/// The meso-structure of given generators (for tests and external generators).
MesoStructure tessellate(const Specimen& specimen, GeneratorSet generators);

/// Whether the segment a-b crosses the notch surface {x = 0, 0 <= y < a0}.
bool crossesNotch(const Vec3& a, const Vec3& b, double notchDepth);

}  // namespace mesofrac::core
