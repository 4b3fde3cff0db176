#pragma once
// The measured means an identification fits: a CSV of the user's (a header line, then geometry,
// mean_peak_load in N, mean_area in N m, count), one row per geometry.
#include <string>
#include <vector>

namespace mesofrac::identify {

struct MeasuredMean {
  std::string geometry;
  double peakLoad = 0, area = 0;
  int count = 0;
};

/// Parses the CSV text (`name` for messages). Throws input::InputError naming the line and column
/// of the first problem (missing column, not a positive number, a geometry twice).
std::vector<MeasuredMean> parseMeasuredMeans(const std::string& text, const std::string& name);

}  // namespace mesofrac::identify
