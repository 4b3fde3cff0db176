#pragma once
// The input schema of the `run` job (a fracture test of a three-point-bend beam: material, random
// field, finite elements, loading, solvers, run output) and its translation into typed settings.
// The defaults come from coupling::FractureRunSettings and the choices from the tables of
// mesofrac/coupling/choice_names.hpp, so the schema and the library cannot disagree.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/coupling/fracture_run_settings.hpp"
#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/input/schema.hpp"
#include "mesofrac/run/facet_field.hpp"
#include "mesofrac/run/mesh_parameters.hpp"
#include "mesofrac/run/output_spec.hpp"

namespace mesofrac::run {

/// A validated `run` input: the analysis settings, the field they read H from and the output files.
struct RunInput {
  coupling::FractureRunSettings settings;  // contactMultipliers reads `field` (when it names a library)
  FacetFieldSpec field;
  OutputSpec output;
};

/// Adds the `Material`, `Random Field`, `Finite Elements`, `Loading`, `Solver` sections and the
/// run's keys of `Output`.
void declareRunParameters(input::Schema& schema);

/// The settings of a validated effective list. Every problem, of one key or of several together
/// (FractureRunSettings::validate), becomes an input::InputError naming the key under the list's root.
RunInput runInputFromParameters(const Teuchos::ParameterList& effective);

/// A coupling::SettingError as the input error at that key under `root`.
input::InputError asInputError(const coupling::SettingError& error, const std::string& root);

}  // namespace mesofrac::run
