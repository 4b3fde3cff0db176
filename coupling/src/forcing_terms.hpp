#pragma once
// Inexact Newton for the bordered direction dq = b + dl a (K b = -F_q, K a = f_ref; BorderedGroup):
// the Krylov solves need only make the direction's linear residual r_b + dl r_a small against what
// the balance test allows, forcing x tolerance x |applied|, so that the linear error adds at most
// that fraction of the tolerance to the next out-of-balance. Half of the allowance goes to each part:
//   ||r_b|| / ||F_q||   <= forcing x tolerance / (2 x relative out-of-balance),
//   ||r_a|| / ||f_ref|| <= forcing x tolerance x |applied| / (2 |dl| ||f_ref||),
// each capped at kLoosest (the Krylov solver never goes tighter than its own tolerance). Free of
// Trilinos, so that the rule can be tested on its own.
#include <algorithm>
#include <cmath>

namespace mesofrac::coupling {

class ForcingTerms {
 public:
  // The loosest relative tolerance given to a solve: far from equilibrium a direction to 1 % still
  // makes steady progress.
  static constexpr double kLoosest = 1e-2;

  // forcing: PathSettings::linearForcing; tolerance: the balance test's, relative to appliedNorm;
  // loadNorm: ||f_ref|| on the free equations.
  ForcingTerms(double forcing, double tolerance, double appliedNorm, double loadNorm)
      : allowed_(0.5 * forcing * tolerance * appliedNorm), appliedNorm_(appliedNorm), loadNorm_(loadNorm) {}

  // Relative tolerance of K b = -F_q at the given relative out-of-balance ||F_q|| / |applied|.
  double residualColumn(double relativeOutOfBalance) const {
    return std::min(kLoosest, allowed_ / std::max(relativeOutOfBalance * appliedNorm_, 1e-300));
  }
  // Relative tolerance of K a = f_ref for the load correction dl.
  double loadColumn(double loadIncrement) const {
    return std::min(kLoosest, allowed_ / std::max(std::fabs(loadIncrement) * loadNorm_, 1e-300));
  }
  // Whether a load column solved to `used` (from an estimate of dl) is too loose for the actual dl
  // by more than a factor 2: then it is solved on, to loadColumn(dl).
  bool tooLoose(double used, double loadIncrement) const { return loadColumn(loadIncrement) < 0.5 * used; }

 private:
  double allowed_, appliedNorm_, loadNorm_;
};

}  // namespace mesofrac::coupling
