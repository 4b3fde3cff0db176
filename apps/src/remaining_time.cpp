#include "remaining_time.hpp"

#include <algorithm>

namespace mesofrac::app {

std::optional<double> remainingSeconds(const std::vector<LoadTime>& history, double peak, double peakSeconds,
                                       double stopFraction) {
  if (history.empty() || !(history.back().load < peak)) return std::nullopt;
  const LoadTime& now = history.back();
  const double stopLoad = stopFraction * peak;
  const double done = (peak - now.load) / (peak - stopLoad);
  if (done < 0.05) return std::nullopt;
  const double toGo = std::max(0.0, now.load - stopLoad);
  double left = (now.seconds - peakSeconds) * toGo / (peak - now.load);  // at the mean rate since the peak

  // The recent rate: from the row before the last quarter of the post-peak rows to the current one.
  const auto firstAfterPeak = std::find_if(history.begin(), history.end(), [&](const LoadTime& r) { return r.seconds > peakSeconds; });
  const long postPeakRows = history.end() - firstAfterPeak;
  const long window = std::max<long>(kRecentSteps, postPeakRows / 4);
  if (postPeakRows > window) {
    const LoadTime& from = *(history.end() - 1 - window);
    const double fall = from.load - now.load;
    if (fall > 0) left = std::max(left, (now.seconds - from.seconds) * toGo / fall);
  }
  return left;
}

}  // namespace mesofrac::app
