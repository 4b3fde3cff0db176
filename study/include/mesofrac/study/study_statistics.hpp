#pragma once
// The statistics of a study from the summaries there are: per geometry and kind (deterministic,
// or the field library), the count of completed runs and the mean and standard deviation of the
// strength, area, energy and crack position and of g(y); written as DIRECTORY/study.h5 and all
// summaries as one row each in DIRECTORY/summaries.csv.
#include <string>
#include <vector>

#include "mesofrac/study/run_summary.hpp"

namespace mesofrac::study {

/// Mean and sample standard deviation (0 for fewer than two values).
struct MeanAndSpread {
  double mean = 0, sd = 0;
};
MeanAndSpread meanAndSpread(const std::vector<double>& values);

struct GroupStatistics {
  std::string geometry, kind;  // kind: "deterministic" or the library's label
  double depth = 0, notchDepth = 0;
  int completed = 0, stopped = 0, failed = 0;
  int used = 0;  // the runs in the statistics: completed, or stopped past their peak (entersStatistics)
  MeanAndSpread peakLoad, nominalStrength, peakOpening, area, dissipatedEnergy, crackPosition, crackDistance;
  MeanAndSpread energyInside, energyOutside;
  int crackOutsideNotch = 0, crackOutsideGauges = 0;  // of the runs used
  std::vector<double> profileHeights, profileAtEndMean, profileAtEndSd, profileAtPeakMean, profileAtPeakSd;
};

/// Groups in order of first appearance; `libraryLabels[i]` names library i.
std::vector<GroupStatistics> studyStatistics(const std::vector<RunSummary>& summaries, const std::vector<std::string>& libraryLabels);

/// Writes study.h5 (the statistics and, per item, its scalars) and summaries.csv, each atomically.
void writeStudyResult(const std::string& directory, const std::vector<RunSummary>& summaries,
                      const std::vector<GroupStatistics>& groups, const std::vector<std::string>& libraryLabels);

/// "deterministic" or the label of the summary's library.
std::string kindOf(const RunSummary& summary, const std::vector<std::string>& libraryLabels);

}  // namespace mesofrac::study
