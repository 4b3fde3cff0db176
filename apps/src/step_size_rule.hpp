#pragma once
// How large the next step of a run is, and what it prescribes: an increment of the control
// variable (m, or N under load control), or, after the switch to energy release control
// (Loading/Dissipation Control: After Peak), the energy the step dissipates (J). Both are halved
// when a step fails and grow by 1.5 after a step of fewer than Fast Iterations Newton iterations;
// the control increment up to Maximum Increment, the dissipation increment while the control
// variable moves less than Maximum Increment a step (it is scaled down when it moves more). The
// first dissipation increment is the last step's dissipation; its minimum is that times
// Minimum Increment / Maximum Increment.
#include <string>

namespace mesofrac::app {

struct StepSizeState {  // what a checkpoint keeps
  double increment = 0;
  bool energyRelease = false;
  double dissipationIncrement = 0, minimumDissipation = 0;
};

class StepSizeRule {
 public:
  StepSizeRule(double initialIncrement, double minimumIncrement, double maximumIncrement, int fastIterations, bool switchAllowed)
      : minimum_(minimumIncrement), maximum_(maximumIncrement), fastIterations_(fastIterations), switchAllowed_(switchAllowed) {
    state_.increment = initialIncrement;
  }

  bool energyRelease() const { return state_.energyRelease; }
  /// The control increment, or under energy release control the dissipation increment (J).
  double increment() const { return state_.energyRelease ? state_.dissipationIncrement : state_.increment; }
  /// Halves the current increment after a failed attempt; false when it fell below its minimum.
  bool cutBack();
  /// The smallest allowed increment, as text with its unit (for the stop message).
  std::string minimumText() const;
  /// After an accepted step of `newtonIterations` in which the control variable moved by `controlChange`.
  void grow(int newtonIterations, double controlChange);
  /// Switches to energy release control with `lastDissipation` J as the first increment; false
  /// when not allowed, already on, or nothing was dissipated.
  bool switchToEnergyRelease(double lastDissipation);

  const StepSizeState& state() const { return state_; }
  void restore(const StepSizeState& s) { state_ = s; }

 private:
  double minimum_, maximum_;
  int fastIterations_;
  bool switchAllowed_;
  StepSizeState state_;
};

}  // namespace mesofrac::app
