#pragma once
// The "left:" estimate of a run's progress line: the wall time until the load has fallen to the stop level.
#include <optional>
#include <vector>

namespace mesofrac::app {

// One committed step of the history: its wall-clock time (s) and its load (N).
struct LoadTime {
  double seconds = 0;
  double load = 0;
};

// The seconds left until the load reaches stopFraction × peak, from the steps after the peak (history ends at the
// current step; peakSeconds is the time of the peak step). Two rates are measured: the mean rate since the peak and
// the rate over the recent steps (the last quarter of the post-peak steps, at least kRecentSteps); the slower one
// decides, because softening tails slow down (Hoover Ba at step 114: the mean since the peak said 2.5 h, its last
// 14 steps 8.4 h). Empty before the load has fallen 5 % of the way to the stop (just past a flat peak the rate is
// meaningless: ~8,000 h on Ca), and while the load is not below the peak.
std::optional<double> remainingSeconds(const std::vector<LoadTime>& history, double peak, double peakSeconds,
                                       double stopFraction);

inline constexpr int kRecentSteps = 5;

}  // namespace mesofrac::app
