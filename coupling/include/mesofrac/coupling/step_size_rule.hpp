#pragma once
// How large the next step of a run is, and what it prescribes: an increment of the control
// variable (m, or N under load control), or, after the switch to energy release control
// (Loading/Dissipation Control: After Peak), the energy the step dissipates (J). Both are halved
// when a step fails and grow by 1.5 after a step of fewer than Fast Iterations Newton iterations;
// the control increment up to Maximum Increment, the dissipation increment while the control
// variable moves less than Maximum Increment a step (it is scaled down when it moves more). The
// first dissipation increment is the last step's dissipation; its minimum is that times
// Minimum Increment / Maximum Increment.
// With a damage target t > 0 (Loading/Damage Increment Target) the rule also steers by the largest
// damage increment of a contact in a step, d, as a fraction r = d / limit of the step's limit
// (Solver/Maximum Damage Increment): after an accepted step the next increment is at most t / r
// times this one (it shrinks when r > t), and a step refused for r > 1 is retried at t / r times
// its increment (between 0.25 and 0.9) instead of half. Without it, a tangent run on Hoover Da had
// every other step refused by the damage limit after converging: the 1.5x growth overshot it.
// An energy release step that cannot converge at its minimum may be tried under the control instead
// (fallBackToControl); the next switch starts energy release control anew from that step's dissipation.
#include <string>

namespace mesofrac::coupling {

struct StepSizeState {  // what a checkpoint keeps
  double increment = 0;
  bool energyRelease = false;
  double dissipationIncrement = 0, minimumDissipation = 0;
};

class StepSizeRule {
 public:
  StepSizeRule(double initialIncrement, double minimumIncrement, double maximumIncrement, int fastIterations, bool switchAllowed,
               double damageTarget = 0)
      : minimum_(minimumIncrement),
        maximum_(maximumIncrement),
        fastIterations_(fastIterations),
        switchAllowed_(switchAllowed),
        damageTarget_(damageTarget) {
    state_.increment = initialIncrement;
  }

  bool energyRelease() const { return state_.energyRelease; }
  /// The control increment, or under energy release control the dissipation increment (J).
  double increment() const { return state_.energyRelease ? state_.dissipationIncrement : state_.increment; }
  /// Cuts the current increment back after a failed attempt (by half, or by the damage target
  /// when the attempt was refused for a damage ratio above 1); false when it fell below its minimum.
  bool cutBack(double damageRatio = 0);
  /// The smallest allowed increment, as text with its unit (for the stop message).
  std::string minimumText() const;
  /// After an accepted step of `newtonIterations` in which the control variable moved by
  /// `controlChange` and the largest damage increment was `damageRatio` times its limit.
  void grow(int newtonIterations, double controlChange, double damageRatio = 0);
  /// Switches to energy release control with `lastDissipation` J as the first increment; false
  /// when not allowed, already on, or nothing was dissipated.
  bool switchToEnergyRelease(double lastDissipation);
  /// Back under the control, with `controlIncrement` bounded by the minimum and maximum increments
  /// (Loading/Control Fallback: an energy release step that failed at its minimum is tried under the
  /// control; the switch after the next post-peak step returns to energy release control).
  void fallBackToControl(double controlIncrement);

  const StepSizeState& state() const { return state_; }
  void restore(const StepSizeState& s) { state_ = s; }

 private:
  double minimum_, maximum_;
  int fastIterations_;
  bool switchAllowed_;
  double damageTarget_;
  StepSizeState state_;
  // The factor by which the increment changes: `usual` bounded by the damage target.
  double damageBound(double usual, double damageRatio) const;
  void scale(double factor);
};

}  // namespace mesofrac::coupling
