#pragma once
// Runs a planned study in-process: MPI_COMM_WORLD split into groups of Ranks Per Run ranks, each
// group taking the next item of the list (largest first) when it is free and running it through
// run::runFracture; an item with a summary is done and skipped, one with a checkpoint continues
// from it, one that fails is recorded with its reason and the study goes on. Then the statistics
// of every summary there is.
#include <mpi.h>

#include <optional>
#include <ostream>

#include "mesofrac/study/study_plan.hpp"

namespace mesofrac::study {

struct StudyRunOptions {
  std::optional<std::size_t> onlyItem;  // run this item alone on all ranks (a scheduler's array job); no statistics
};

/// What an invocation did.
struct StudyRunReport {
  int ran = 0, skipped = 0, failed = 0, stopped = 0;  // items run now (of them failed, stopped), items done before
};

/// Builds the libraries of Random Fields/Field Inputs that are not there yet (rank 0; collective).
void buildStudyFields(const StudyPlan& plan, MPI_Comm world, std::ostream& log);

/// Collective on `world`; builds the missing field libraries first. Progress (one line per finished run, with the time left) goes to `log`
/// on each group's first rank; each run's own steps to DIRECTORY/items/NAME.log.
StudyRunReport runStudy(const StudySpec& spec, const StudyPlan& plan, MPI_Comm world, std::ostream& log,
                        const StudyRunOptions& options = {});

/// The statistics of the plan's items that have a summary (study.h5, summaries.csv; rank 0 of
/// `world` writes). Returns how many items have none yet.
std::size_t aggregateStudy(const StudySpec& spec, const StudyPlan& plan, MPI_Comm world, std::ostream& log);

/// Creates DIRECTORY/items (rank 0); input::InputError at Study/Directory when it cannot.
void prepareStudyDirectory(const StudySpec& spec, MPI_Comm world);

}  // namespace mesofrac::study
