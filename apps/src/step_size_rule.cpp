#include "step_size_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mesofrac::app {

bool StepSizeRule::cutBack() {
  if (state_.energyRelease) {
    state_.dissipationIncrement *= 0.5;
    return state_.dissipationIncrement >= state_.minimumDissipation;
  }
  state_.increment *= 0.5;
  return state_.increment >= minimum_;
}

std::string StepSizeRule::minimumText() const {
  char b[64];
  if (state_.energyRelease) std::snprintf(b, sizeof b, "dissipation increments down to the minimum (%.3g mJ)", 1e3 * state_.minimumDissipation);
  else std::snprintf(b, sizeof b, "increments down to the minimum (%.3g)", minimum_);
  return b;
}

void StepSizeRule::grow(int newtonIterations, double controlChange) {
  const bool fast = newtonIterations < fastIterations_;
  if (!state_.energyRelease) {
    state_.increment = std::min(maximum_, fast ? 1.5 * state_.increment : state_.increment);
    return;
  }
  if (fast) state_.dissipationIncrement *= 1.5;
  if (std::fabs(controlChange) > maximum_) state_.dissipationIncrement *= maximum_ / std::fabs(controlChange);
}

bool StepSizeRule::switchToEnergyRelease(double lastDissipation) {
  if (!switchAllowed_ || state_.energyRelease || !(lastDissipation > 0)) return false;
  state_.energyRelease = true;
  state_.dissipationIncrement = lastDissipation;
  state_.minimumDissipation = lastDissipation * minimum_ / maximum_;
  return true;
}

}  // namespace mesofrac::app
