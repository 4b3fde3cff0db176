#pragma once
// The measuring and loading pieces of a three-point-bend beam: the rigid loading plate, the
// crack-mouth gauge (on an unnotched beam the same finite-base gauge across mid-span, as the
// experiment's) and, under Gauge control, the adjacent bottom gauges centred at mid-span. Errors
// name the setting that placed the piece.
#include <vector>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/dof_layout.hpp"
#include "mesofrac/coupling/fracture_run_settings.hpp"
#include "mesofrac/coupling/linear_functional.hpp"

namespace mesofrac::coupling {

struct BeamInstruments {
  RigidMaster plate;
  LinearFunctional cmod;                 // mean u_x difference across the notch mouth (or mid-span)
  std::vector<LinearFunctional> gauges;  // Gauge control only
};

/// Throws SettingError (Loading/Plate Width, CMOD Gauge Length or Gauge Length) when a piece finds no nodes.
BeamInstruments beamInstruments(const LoadingSettings& loading, const core::MesoStructure& band);

}  // namespace mesofrac::coupling
