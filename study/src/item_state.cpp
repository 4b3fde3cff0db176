#include "mesofrac/study/item_state.hpp"

#include <filesystem>
#include <stdexcept>

#include "mesofrac/run/checkpoint_file.hpp"
#include "mesofrac/study/summary_file.hpp"

namespace mesofrac::study {

std::string ItemState::word() const {
  switch (kind) {
    case Kind::ToRun: return "to_run";
    case Kind::AtCheckpoint:
      return checkpointStep >= 0 ? "checkpoint_at_step_" + std::to_string(checkpointStep) : std::string("checkpoint_unreadable");
    case Kind::Completed: return "completed";
    case Kind::Stopped: return "stopped";
    case Kind::Failed: return "failed";
  }
  return "to_run";
}

ItemState itemState(const StudySpec& spec, const StudyItem& item) {
  namespace fs = std::filesystem;
  ItemState state;
  const std::string summary = summaryFileName(spec, item);
  if (fs::exists(summary)) {
    const std::string status = readSummary(summary).status;
    if (status == "completed") state.kind = ItemState::Kind::Completed;
    else if (status == "stopped") state.kind = ItemState::Kind::Stopped;
    else if (status == "failed") state.kind = ItemState::Kind::Failed;
    else throw std::runtime_error(summary + ": status '" + status + "', not completed, stopped or failed");
    return state;
  }
  const std::string checkpoint = run::checkpointFileName(resultFileName(spec, item));
  if (fs::exists(checkpoint)) {
    state.kind = ItemState::Kind::AtCheckpoint;
    try {
      state.checkpointStep = run::checkpointStep(checkpoint);
    } catch (const run::CheckpointError&) {
      state.checkpointStep = -1;  // the study starts such an item anew: not an error of the listing
    }
  }
  return state;
}

}  // namespace mesofrac::study
