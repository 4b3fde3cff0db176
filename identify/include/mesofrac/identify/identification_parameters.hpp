#pragma once
// The input of an identification (`Job: identify`, the `Identify` section, EVSB 2015 section 3.1,
// Eq. 8): the ensemble of runs each evaluation makes (geometries and grain seeds, as a study's), the
// measured means to fit, the material parameters to identify and the optimizer's settings.
#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

#include "mesofrac/input/schema.hpp"
#include "mesofrac/study/study_parameters.hpp"

namespace mesofrac::identify {

enum class Optimizer { NelderMead, Subplex, Bobyqa, Cobyla };

struct IdentificationSpec {
  study::StudySpec ensemble;           // geometries, seeds, base inputs, Area Opening (no libraries)
  std::string measuredFile;            // CSV: geometry, mean_peak_load [N], mean_area [N m], count
  std::vector<std::string> parameters; // Material keys: Tensile Strength, Tensile Fracture Energy, Matrix Modulus, Alpha
  double boundsFactor = 2;             // each parameter within [x0 / factor, x0 * factor] of its base input value x0
  Optimizer optimizer = Optimizer::NelderMead;
  double relativeTolerance = 2e-3;     // on the parameters
  int maximumEvaluations = 60;
  std::string outputFile = "identification.csv";
};

/// The Material keys that may be identified.
const std::vector<std::string>& identifiableParameters();

/// Adds the `Identify` section (keys required with `Job: identify`).
void declareIdentificationParameters(input::Schema& schema);

/// The spec of a validated effective list (root `mesofrac`, Job: identify); input::InputError for
/// a rule between keys.
IdentificationSpec identificationSpecFromParameters(const Teuchos::ParameterList& effective);

}  // namespace mesofrac::identify
