#pragma once
// The input of a study (`Job: study`, the `Study` section): which run inputs, geometries, grain
// seeds and random-field realizations make up the ensemble, where its files go and how the runs
// share the ranks. Translated into a StudySpec; the items themselves are planned by study_plan.hpp.
#include <Teuchos_ParameterList.hpp>
#include <string>
#include <vector>

#include "mesofrac/input/schema.hpp"
#include "mesofrac/study/run_summary.hpp"

namespace mesofrac::study {

struct StudySpec {
  /// Run inputs (`Job: run`) that give everything but the geometry, the seed, the field and the
  /// output file: Base Input for the notched beams, Shallow Base Input for those without a notch or
  /// with a0/D <= shallowNotchRatio (paths as written, relative to the working directory).
  std::string baseInput, shallowBaseInput;
  double shallowNotchRatio = 0.075;
  /// Hoover beam names ("Da" ... "Ae": core::hooverBeam) or run input files (NAME.yaml: that input
  /// is the run, its own Specimen kept).
  std::vector<std::string> geometries;
  std::vector<int> seeds;               // the deterministic runs: one per grain seed and geometry
  std::vector<std::string> libraries;   // `mesofrac field` result files, one per correlation length
  std::vector<std::string> fieldInputs; // field inputs (Job: field) whose libraries the study builds once, in DIRECTORY/fields
  int realizations = 0;                 // stochastic runs per library and geometry: realizations 0 .. n-1
  int firstStochasticSeed = 1;          // realization i is run with grain seed firstStochasticSeed + i
  std::string directory = "study";      // items/ (summaries, checkpoints), study.h5, summaries.csv
  int ranksPerRun = 1;
  bool keepResultFiles = false;         // keep every run's result file (items/NAME.h5) next to its summary
  SummaryOptions summary;               // how each run's summary measures (Profile Bin Height, Area Opening, ...)
};

/// Adds the `Study` section (keys required with `Job: study`).
void declareStudyParameters(input::Schema& schema);

/// The spec of a validated effective list (root `mesofrac`, Job: study). input::InputError for a
/// rule between keys (no runs at all, realizations without a library).
StudySpec studySpecFromParameters(const Teuchos::ParameterList& effective);

}  // namespace mesofrac::study
