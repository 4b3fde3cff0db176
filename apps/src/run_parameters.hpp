#pragma once
// The input schema of the `run` job (a fracture test of a three-point-bend beam: model, loading,
// path control, solvers) and its translation. Geometry and grains come from the `mesh` sections.
#include <Teuchos_ParameterList.hpp>

#include "facet_field.hpp"
#include "mesh_parameters.hpp"
#include "mesofrac/core/csl_law.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/discrete_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"

namespace mesofrac::app {

enum class RunControl { Cmod, Gauge, Displacement, Load };

struct RunJob {
  MeshJob meso;  // Specimen (a beam), Meso-Structure, Output
  coupling::ElasticConstants discrete;
  core::CslParameters csl;
  double feYoungModulus = 36.5e9, fePoissonRatio = 0.19, elementSize = 0.005;
  coupling::InterfaceRotations interfaceRotations = coupling::InterfaceRotations::Slaved;
  coupling::InterfaceContacts interfaceContacts = coupling::InterfaceContacts::Damaging;
  double density = 2400;
  bool selfWeight = true;
  bool balanceAgainstLargestLoad = false;  // Solver/Out-of-Balance Reference: 'Largest Load'
  RunControl control = RunControl::Cmod;
  double plateWidth = 0.01, cmodGaugeLength = 0.01;
  double gaugeLength = 0.01;  // base of each bottom gauge (Gauge control)
  int gaugeCount = 7;          // adjacent gauges centred at mid-span
  double initialIncrement = 2e-6, minimumIncrement = 1e-9, maximumIncrement = 2e-5;  // m (CMOD, displacement) or N
  int fastIterations = 20;                        // a step converging in fewer grows the next increment
  double damageIncrementTarget = 0;               // StepSizeRule's damage target (0: off)
  bool dissipationAfterPeak = false;              // Loading/Dissipation Control: After Peak
  double stopFraction = 0.3, maximumControl = 0.01;  // stop below this fraction of the peak load, or at this control
  int maximumSteps = 2000;
  int stateInterval = 10;
  int checkpointInterval = 10;  // 0: no checkpoints
  coupling::LinearSolverSettings linear;
  coupling::PathSettings path;
  FacetFieldSpec field;  // random multiplier H per contact (none by default)
  std::string inputText;  // the input file as written (stored in results and checkpoints for --restart)
};

/// Adds the `Material`, `Finite Elements`, `Loading` and `Solver` sections.
void declareRunParameters(input::Schema& schema);
/// Cross-key problems become input::InputError naming the key.
RunJob runJobFromParameters(const Teuchos::ParameterList& effective);

}  // namespace mesofrac::app
