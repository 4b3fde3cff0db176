#pragma once
// The public entry point of a fracture run from an input parameter list (the content of a
// `mesofrac run` input file): validate, translate, build, run, and optionally write the result
// and checkpoint files. A program that breaks a beam needs three calls:
//
//   const Teuchos::ParameterList input = mesofrac::input::parseYaml(text, "beam.yaml");
//   const Teuchos::ParameterList effective = mesofrac::run::validateRunInput(input);
//   const mesofrac::coupling::FractureRunResult result = mesofrac::run::runFracture(effective, comm);
//
// Typed settings go straight to coupling::FractureAnalysis (mesofrac/coupling/fracture_analysis.hpp).
#include <mpi.h>

#include <Teuchos_ParameterList.hpp>
#include <functional>
#include <string>

#include "mesofrac/coupling/fracture_history.hpp"
#include "mesofrac/coupling/fracture_observer.hpp"
#include "mesofrac/input/schema.hpp"
#include "mesofrac/run/run_parameters.hpp"

namespace mesofrac::coupling {
class FractureAnalysis;
}

namespace mesofrac::run {

/// The schema of a run input: root `mesofrac`, `Job: run`, Specimen, Meso-Structure, Material,
/// Random Field, Finite Elements, Loading, Solver, Output (doc/parameters.md).
const input::Schema& runSchema();

/// Checks a user list (root `mesofrac`) against runSchema(); the effective list with every
/// default filled in. input::InputError on the first problem.
Teuchos::ParameterList validateRunInput(const Teuchos::ParameterList& user);

struct RunOptions {
  /// Write Output/File (HDF5 + XDMF) at the end and a checkpoint every Output/Checkpoint
  /// Interval steps (rank 0). Off: nothing touches the file system.
  bool writeFiles = false;
  /// Continue from this checkpoint (written by a run of the same input).
  std::string restartFrom;
  /// The input as written, stored in the files for --restart; empty: the effective list as YAML.
  std::string inputText;
  /// Progress (called on every rank); may be null.
  coupling::FractureObserver* observer = nullptr;
  /// Called (on every rank) once the model is built, before the first step: a caller that needs
  /// the meso-structure (band()) or the settings of the run keeps what it needs; may be empty.
  std::function<void(const coupling::FractureAnalysis&)> modelBuilt;
};

/// Runs a validated effective list on `comm` (collective). input::InputError for settings that
/// break a rule (named by key) or a checkpoint that does not belong to this input; the result's
/// status says whether the run completed or stopped (and why).
coupling::FractureRunResult runFracture(const Teuchos::ParameterList& effective, MPI_Comm comm, const RunOptions& options = {});
/// The same for a list already translated (runInputFromParameters(effective)).
coupling::FractureRunResult runFracture(const Teuchos::ParameterList& effective, const RunInput& input, MPI_Comm comm,
                                        const RunOptions& options = {});

}  // namespace mesofrac::run
