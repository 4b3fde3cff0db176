#pragma once
// The items of a study: one fracture run per geometry and grain seed (deterministic) and per
// geometry, library and realization (stochastic), each with its complete, validated run input,
// in a fixed order (the index `mesofrac study --item N` takes). Planning reads the base inputs and
// the field libraries and checks every item's input, so bad input is refused before any run.
#include <mpi.h>

#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

#include "mesofrac/study/study_parameters.hpp"

namespace mesofrac::study {

struct StudyItem {
  std::size_t index = 0;  // position in the plan
  std::string name;       // file-name safe: "Da_s3" (deterministic), "Da_f1_r7" (library 1, realization 7)
  std::string geometry;   // as the study names it
  int seed = 0;           // Meso-Structure/Seed
  int library = -1;       // index into StudySpec::libraries; -1: deterministic (H = 1)
  int realization = -1;
  double cost = 0;        // relative work (the band's volume, m^3): the largest runs go first
  Teuchos::ParameterList input;  // the effective run input (root `mesofrac`)
};

/// A field library the study builds (Random Fields/Field Inputs).
struct PlannedField {
  std::string file;                   // DIRECTORY/fields/NAME.h5
  Teuchos::ParameterList input;       // the field input's effective list (root `mesofrac`, Job: field)
};

struct StudyPlan {
  std::vector<StudyItem> items;
  std::vector<std::string> libraryLabels;  // per library: its file name without directory and extension
  std::vector<PlannedField> fields;        // the libraries to build, after the given ones in the library order
};

/// Every item of the study, deterministic ones first, seed by seed (each seed's geometries in order),
/// then realization by realization, library by library. Rank 0 reads
/// the files and broadcasts them; throws input::InputError identically on every rank (unknown
/// geometry, unreadable or invalid base input, missing library, too few realizations in one).
StudyPlan planStudy(const StudySpec& spec, MPI_Comm comm);

/// DIRECTORY/items/NAME.summary.h5, NAME.h5 (the run's result file; its checkpoint is NAME.checkpoint.h5).
std::string summaryFileName(const StudySpec& spec, const StudyItem& item);
std::string resultFileName(const StudySpec& spec, const StudyItem& item);

/// Every item, largest cost first (plan order among equal costs): the order in which the groups take
/// them, each group its next item when it is free (so the longest runs do not come last).
std::vector<std::size_t> itemsByCost(const StudyPlan& plan);

}  // namespace mesofrac::study
