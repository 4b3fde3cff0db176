#pragma once
// The input schema of the `mesh` job (specimen and meso-structure) and its translation.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/core/specimen.hpp"
#include "mesofrac/input/schema.hpp"
#include "mesofrac/run/output_spec.hpp"

namespace mesofrac::run {

struct MeshJob {
  core::Specimen specimen;
  core::PlacementOptions placement;
  OutputSpec output;
};

/// Adds the `Specimen` and `Meso-Structure` sections.
void declareMeshParameters(input::Schema& schema);

/// Reads a validated effective list; cross-key problems (notch deeper than the beam, d_min >
/// d_max, unreachable volume fraction, band wider than the beam, ...) become input::InputError
/// naming the key.
MeshJob meshJobFromParameters(const Teuchos::ParameterList& effective);

}  // namespace mesofrac::run
