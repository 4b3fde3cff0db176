#pragma once
// Where an item of a study stands, from the files in DIRECTORY/items alone (what `mesofrac study
// --list` shows, so a study grown over several days or by an array job can be followed): done (its
// summary's status), with a checkpoint and no summary (under way, or interrupted: the next run
// continues from it), or still to run.
#include <string>

#include "mesofrac/study/study_plan.hpp"

namespace mesofrac::study {

struct ItemState {
  enum class Kind { ToRun, AtCheckpoint, Completed, Stopped, Failed };
  Kind kind = Kind::ToRun;
  int checkpointStep = -1;  // AtCheckpoint (under way or interrupted): the last step its checkpoint holds; -1 when it cannot be read
  /// One word, no blanks (a column of --list): to_run, checkpoint_at_step_N (checkpoint_unreadable: the
  /// next run starts the item anew), completed, stopped, failed.
  std::string word() const;
};

/// Reads the item's summary (its status) or its checkpoint's step. A summary that cannot be read is
/// reported as an exception naming the file (a study would stop on it too).
ItemState itemState(const StudySpec& spec, const StudyItem& item);

}  // namespace mesofrac::study
