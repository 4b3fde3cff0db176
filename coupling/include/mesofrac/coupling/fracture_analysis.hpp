#pragma once
// A complete fracture run of a three-point-bend beam (EVSB 2015 section 4; doc/model.md,
// "Path following"): it builds the meso-structure, the coupled model and its linear system from
// the settings, applies the self-weight, then steps the control (CMOD, largest bottom gauge, plate
// displacement or load; energy release control after the peak when asked) with cut-backs, the
// step-size rule and the stop criteria, until the load falls below the stop fraction of its
// maximum, the control or the step count reaches its limit, or a step cannot go on. It saves
// states and offers checkpoints through a FractureObserver and never touches the file system.
//
//   coupling::FractureRunSettings settings;  // ... filled in
//   coupling::FractureAnalysis analysis(settings, MPI_COMM_WORLD);
//   const coupling::FractureRunResult result = analysis.run();
#include <mpi.h>

#include <memory>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/coupling/fracture_history.hpp"
#include "mesofrac/coupling/fracture_observer.hpp"
#include "mesofrac/coupling/fracture_run_settings.hpp"

namespace mesofrac::coupling {

class FractureAnalysis {
 public:
  /// Validates the settings (SettingError) and builds the model on `comm` (every rank builds the
  /// same geometry from the seed; the linear system is partitioned over the ranks).
  FractureAnalysis(FractureRunSettings settings, MPI_Comm comm);
  ~FractureAnalysis();
  FractureAnalysis(const FractureAnalysis&) = delete;
  FractureAnalysis& operator=(const FractureAnalysis&) = delete;

  /// Continue from a checkpoint instead of starting afresh: its state and the result so far
  /// (history, saved states). std::invalid_argument when it does not match the model; SettingError
  /// when it cannot come from these settings. Call before run().
  void resume(const FractureCheckpoint& checkpoint, FractureRunResult resultSoFar);

  /// Runs to the end (collective). The result's status is Completed or Stopped (a step that
  /// could not go on: the history so far, and the reason).
  FractureRunResult run(FractureObserver* observer = nullptr);

  const FractureRunSettings& settings() const;
  /// The discrete band (grains, facets: one contact per facet).
  const core::MesoStructure& band() const;

  /// The built model, its solvers and instruments: opaque (Trilinos stays in the .cpp).
  struct Model;

 private:
  std::unique_ptr<Model> m_;
};

}  // namespace mesofrac::coupling
