#pragma once
// The input schema of the `field` job and its translation into stochastic-library options.
#include <Teuchos_ParameterList.hpp>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mesofrac/input/schema.hpp"
#include "mesofrac/run/output_spec.hpp"
#include "mesofrac/stochastic/distribution.hpp"
#include "mesofrac/stochastic/field_library.hpp"

namespace mesofrac::run {

/// Where the realizations are evaluated.
struct EvaluationSpec {
  enum class Kind { FieldGrid, Grid, PointsFile } kind = Kind::FieldGrid;
  stochastic::RegularGrid grid;  // for FieldGrid and Grid
  std::string pointsFile;        // for PointsFile
  std::string pointsDataset;     // dataset inside an HDF5 points file
  std::vector<int> realizations;  // indices to evaluate (all when empty)
};

struct FieldJob {
  stochastic::SeparableFieldOptions field;
  stochastic::FieldLibraryOptions library;
  std::shared_ptr<const stochastic::Distribution> marginal;
  bool normalizeVariance = false;
  bool fitNatafLength = true;  // Nataf Correction: Fitted Length
  EvaluationSpec evaluation;
  OutputSpec output;
};

/// Adds the `Field`, `Realizations`, `Evaluation` and `Output` sections to a schema.
void declareFieldParameters(input::Schema& schema);

/// Reads a validated effective list. Throws input::InputError for cross-key constraints the
/// schema cannot express (a graft without a Gaussian core, realization index out of range, ...).
FieldJob fieldJobFromParameters(const Teuchos::ParameterList& effective);

}  // namespace mesofrac::run
