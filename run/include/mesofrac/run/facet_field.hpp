#pragma once
// The random multiplier H of every contact (EVSB 2015 section 2.3): one realization of a field
// library written by `mesofrac field`, evaluated at the facet centroids and transformed by the
// library's marginal. The same field scales f_t, f_s, G_t and G_s of the contact.
#include <array>
#include <string>
#include <vector>

#include "mesofrac/core/meso_structure.hpp"

namespace mesofrac::run {

struct FacetFieldSpec {
  std::string libraryFile;  // empty: no field (H = 1)
  int realization = 0;
  std::array<double, 3> offset{0, 0, 0};  // field coordinates = beam coordinates + offset
  bool normalizeVariance = false;
};

/// H per contact of `band`. Throws input::InputError naming `keyRoot`/... for a missing file, a
/// realization out of range or facets outside the field's grid.
std::vector<double> facetMultipliers(const FacetFieldSpec& spec, const core::MesoStructure& band, const std::string& keyRoot);

}  // namespace mesofrac::run
