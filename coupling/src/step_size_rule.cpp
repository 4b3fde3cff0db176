#include "mesofrac/coupling/step_size_rule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mesofrac::coupling {

void StepSizeRule::scale(double factor) {
  if (state_.energyRelease) state_.dissipationIncrement *= factor;
  else state_.increment *= factor;
}

double StepSizeRule::damageBound(double usual, double damageRatio) const {
  if (!(damageTarget_ > 0) || !(damageRatio > 0)) return usual;
  return std::min(usual, damageTarget_ / damageRatio);
}

bool StepSizeRule::cutBack(double damageRatio) {
  scale(damageTarget_ > 0 && damageRatio > 1 ? std::clamp(damageTarget_ / damageRatio, 0.25, 0.9) : 0.5);
  return state_.energyRelease ? state_.dissipationIncrement >= state_.minimumDissipation : state_.increment >= minimum_;
}

std::string StepSizeRule::minimumText() const {
  char b[64];
  if (state_.energyRelease) std::snprintf(b, sizeof b, "dissipation increments down to the minimum (%.3g mJ)", 1e3 * state_.minimumDissipation);
  else std::snprintf(b, sizeof b, "increments down to the minimum (%.3g)", minimum_);
  return b;
}

void StepSizeRule::grow(int newtonIterations, double controlChange, double damageRatio) {
  const double factor = damageBound(newtonIterations < fastIterations_ ? 1.5 : 1.0, damageRatio);
  if (!state_.energyRelease) {
    state_.increment = std::max(minimum_, std::min(maximum_, factor * state_.increment));
    return;
  }
  state_.dissipationIncrement = std::max(state_.minimumDissipation, factor * state_.dissipationIncrement);
  if (std::fabs(controlChange) > maximum_) state_.dissipationIncrement *= maximum_ / std::fabs(controlChange);
}

bool StepSizeRule::switchToEnergyRelease(double lastDissipation) {
  if (!switchAllowed_ || state_.energyRelease || !(lastDissipation > 0)) return false;
  state_.energyRelease = true;
  state_.dissipationIncrement = lastDissipation;
  state_.minimumDissipation = lastDissipation * minimum_ / maximum_;
  return true;
}

void StepSizeRule::fallBackToControl(double controlIncrement) {
  state_.energyRelease = false;
  state_.increment = std::clamp(controlIncrement, minimum_, maximum_);
}

}  // namespace mesofrac::coupling
