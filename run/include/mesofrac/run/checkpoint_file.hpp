#pragma once
// Checkpoints of a `run`: a result file (history and saved states so far) plus a /checkpoint
// group with everything the path following needs to continue as if never stopped: the committed
// displacements, the last Krylov solutions (the next solves' initial guesses), the load factor and
// energies, the increment and the peak, and every contact's committed damage state and strain.
// Written atomically next to the result (RESULT.checkpoint.h5) every Output/Checkpoint Interval
// steps, so a run killed at any moment resumes from its last checkpoint with
// `mesofrac run --restart RESULT.checkpoint.h5`.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesofrac/coupling/fracture_history.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/run/result_file.hpp"

namespace mesofrac::run {

/// A checkpoint as read back: the analysis state, and the effective parameters it was written with (YAML).
struct Checkpoint {
  coupling::FractureCheckpoint state;
  std::string parameters;
};

/// The format a checkpoint declares (attribute "format" of /checkpoint); another one is refused.
constexpr const char* kCheckpointFormat = "mesofrac run checkpoint 1";

/// A checkpoint that cannot be used: unreadable, truncated, corrupt (a checksum), not a checkpoint,
/// of another format, or of another model. An input error (`mesofrac run --restart` exits with 2);
/// a study starts the item anew instead.
class CheckpointError : public input::InputError {
 public:
  CheckpointError(const std::string& file, const std::string& why);
};

std::string checkpointFileName(const std::string& resultFile);

/// Rank 0 writes the checkpoint file atomically (result content + /checkpoint).
void writeCheckpoint(const std::string& resultFile, const Teuchos::ParameterList& effective, const core::MesoStructure& band,
                     const FractureRunResult& result, const std::string& inputText, const coupling::FractureCheckpoint& checkpoint);

/// The input stored in a checkpoint (to validate it again). Throws CheckpointError.
std::string checkpointInput(const std::string& checkpointFile);
/// The last step a checkpoint holds (the run continues with the next), without reading its state. Throws CheckpointError.
int checkpointStep(const std::string& checkpointFile);
/// The lines of the effective parameters (YAML) that differ between a checkpoint and the run that
/// resumes it, trimmed: `was` only in the checkpoint's, `now` only in the resuming run's (a default
/// changed since it was written, or its stored input was edited).
struct ParameterChanges {
  std::vector<std::string> was, now;
  bool empty() const { return was.empty() && now.empty(); }
};
ParameterChanges parameterChanges(const std::string& checkpointParameters, const std::string& currentParameters);
/// Reads a checkpoint (every rank may call it); the history and states go into `result`. Throws
/// CheckpointError naming the file.
Checkpoint readCheckpoint(const std::string& checkpointFile, FractureRunResult& result);

}  // namespace mesofrac::run
