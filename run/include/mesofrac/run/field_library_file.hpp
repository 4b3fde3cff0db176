#pragma once
// A field library from a `field` input: the Nataf length fit, the library itself (the same on every
// rank, from the seed), and its `/field` group in a result file (what Random Field/Library File and
// stochastic::FieldLibrary::load read). Shared by `mesofrac field` and the studies that build their
// libraries.
#include <Teuchos_ParameterList.hpp>
#include <string>

#include "mesofrac/input/schema.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/run/field_parameters.hpp"
#include "mesofrac/stochastic/field_library.hpp"
#include "mesofrac/stochastic/nataf.hpp"

namespace mesofrac::run {

struct BuiltFieldLibrary {
  stochastic::FieldLibrary library;
  stochastic::LengthScaleFit fit;  // of the Gaussian correlation length to the target correlation of H
  double lengthScale = 1;          // applied: fit.scale, or 1 with Nataf Correction: None
  double seconds = 0;
};

/// Builds the library of a field input (deterministic: every rank gets the same).
BuiltFieldLibrary buildFieldLibrary(const FieldJob& job);

/// Writes /input (the effective parameters, format "mesofrac field result 1") and /field (the library,
/// its marginal and the Nataf fit).
void writeFieldLibrary(io::Hdf5File& file, const Teuchos::ParameterList& effective, const FieldJob& job, const BuiltFieldLibrary& built);

/// The format of a field result (attribute "format" of /input).
constexpr const char* kFieldResultFormat = "mesofrac field result 1";

/// Throws std::runtime_error unless `file` holds a field library this mesofrac reads: a /field group,
/// a format (when declared) of kFieldResultFormat, and an intact marginal; the library's own arrays
/// are checked by stochastic::FieldLibrary::load.
void requireFieldLibrary(const io::Hdf5File& file);

/// The schema of a field input alone (root `mesofrac`, Job: field: Field, Realizations, Evaluation, Output).
const input::Schema& fieldSchema();

}  // namespace mesofrac::run
