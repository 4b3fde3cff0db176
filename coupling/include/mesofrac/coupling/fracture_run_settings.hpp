#pragma once
// Everything a fracture run of a three-point-bend beam needs, as typed settings: one struct per
// section of the `mesofrac run` input file, with the same defaults (the input schema takes its
// defaults from here). validate() checks the rules that tie settings together, the same for a
// library user and for the command line. Units: m, Pa, N, J, kg/m^3 (doc/model.md).
#include <functional>
#include <string>
#include <vector>

#include "mesofrac/core/csl_law.hpp"
#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/core/specimen.hpp"
#include "mesofrac/coupling/choice_names.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/discrete_model.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"

namespace mesofrac::coupling {

/// Material/...: the discrete model's contacts (doc/model.md, "Constitutive law").
struct MaterialSettings {
  double matrixModulus = 29.1e9;            // E_c, Pa
  double aggregateToMatrixRatio = 3;        // E_a / E_c
  double alpha = 0.266;                     // E_T / E_N
  double tensileStrength = 2.5e6;           // f_t, Pa (a placeholder: EVSB 2015 identifies it)
  double tensileFractureEnergy = 30;        // G_t, J/m^2 (a placeholder)
  double shearStrengthRatio = 3;            // f_s / f_t
  double shearEnergyRatio = 16;             // G_s / G_t
  double compressiveStrengthRatio = 16;     // f_c / f_t
  double compressiveHardeningRatio = 0.26;  // K_c / E_c
  double density = 2400;                    // kg/m^3, for the self-weight

  ElasticConstants elasticConstants() const;
  core::CslParameters cslParameters() const;
};

/// Finite Elements/...: the linear elastic hex8 region outside the discrete band.
struct FiniteElementSettings {
  double youngModulus = 36.5e9;  // Pa
  double poissonRatio = 0.19;
  double elementSize = 0.005;  // target hex8 size along x at the interface, m
  double gradingRatio = 1.0;    // growth of the x size per element away from the band (1: uniform)
  double maximumElementSize = 0.02;  // m, the graded x size's cap
  bool incompatibleModes = false;     // hex8 with incompatible modes (no bending lock)
  InterfaceRotations interfaceRotations = InterfaceRotations::Slaved;
  InterfaceContacts interfaceContacts = InterfaceContacts::Damaging;
};

/// Loading/...: supports, plate, gauges, the control and its step sizes, the end of the run.
struct LoadingSettings {
  RunControl control = RunControl::Cmod;
  bool selfWeight = true;
  double plateWidth = 0.01;       // rigid loading plate on the top at mid-span, m
  double cmodGaugeLength = 0.01;  // base of the crack-mouth (or mid-span bottom) gauge, m
  double gaugeLength = 0.01;      // Gauge control: base of each bottom gauge, m
  int gaugeCount = 7;             // Gauge control: adjacent gauges centred at mid-span
  double initialIncrement = 2e-6, minimumIncrement = 1e-9, maximumIncrement = 2e-5;  // m, or N under Load control
  int fastIterations = 20;           // a step converging in fewer Newton iterations grows the next increment
  double damageIncrementTarget = 0;  // StepSizeRule's damage target (0: off)
  DissipationControl dissipationControl = DissipationControl::Off;
  // An energy release step that cannot converge at the minimum dissipation increment is tried under
  // Control (from the last step's change of the control variable, cut back as usual) before the run
  // ends; energy release control resumes after it. Only while the control variable still grows.
  bool controlFallback = false;
  double stopFraction = 0.3;     // the run ends when the load falls below this fraction of its maximum
  double maximumControl = 0.01;  // ... or when the control variable reaches this (m or N)
  int maximumSteps = 2000;       // ... or after this many steps
};

/// Solver/...: linear solver and Newton path following (Loading/Energy Release ... are in `path`).
struct SolverSettings {
  LinearSolverSettings linear;
  PathSettings path;
  BalanceReference balanceReference = BalanceReference::CurrentLoad;
  // A step refused by PathSettings::maxDamageIncrement at the minimum increment is taken as it converged
  // (the equilibrium is one; only the limit's resolution is out of reach) instead of ending the run.
  bool acceptDamageAtMinimum = true;
  // A step that still stalls at the minimum increment is taken at its best iterate when that is within
  // this many times the tolerance, instead of ending the run (1: never). A last resort, unlike
  // PathSettings::stallAcceptanceFactor on every attempt: the runs that would go on anyway are unchanged.
  double stallAcceptanceAtMinimum = 1;
};

/// Output/... of a run that concern the analysis itself (the files are the caller's).
struct RunOutputSettings {
  int stateInterval = 10;       // save displacements and damage every this many steps (and the last)
  int checkpointInterval = 10;  // offer a checkpoint every this many steps (0: never)
  bool traceCutBacks = false;   // report why every failed attempt failed
  bool peakState = false;       // also save the state of each new largest load, keeping only the last: the state at the peak
};

/// The random multiplier H of f_t, f_s, G_t, G_s per contact of the band that the run builds
/// (EVSB 2015 section 2.3); empty function or empty result: H = 1.
using ContactMultipliers = std::function<std::vector<double>(const core::MesoStructure& band)>;

struct FractureRunSettings {
  core::Specimen specimen;             // Specimen/... (a three-point-bend beam)
  core::PlacementOptions mesoStructure;  // Meso-Structure/...
  MaterialSettings material;
  FiniteElementSettings finiteElements;
  LoadingSettings loading;
  SolverSettings solver;
  RunOutputSettings output;
  ContactMultipliers contactMultipliers;

  /// Throws SettingError naming the first setting that breaks a rule: sizes of the specimen and
  /// the grains, and every rule that ties settings together (CMOD control needs a notch, the
  /// tangent needs GMRES, energy release control needs the tangent, increments in order, the
  /// plate and gauges on the band, ...).
  void validate() const;
};

}  // namespace mesofrac::coupling
