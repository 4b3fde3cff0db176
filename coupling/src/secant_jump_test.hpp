#pragma once
// The secant test of an energy release step: did the iteration land on the secant of the last state
// (an elastic unloading) instead of the softening branch?
//
// A step dissipates dD = 1/2 u0 u1 (P0/u0 - P1/u1) for the load P and its work-conjugate displacement
// u, i.e. dD / E0 = u1/u0 - P1/P0 with the elastic energy E0 = 1/2 P0 u0. Along the secant (u/P fixed)
// nothing is dissipated, so a small prescribed dD is met by a state far down the secant, and the
// ratio r = (|dP|/P0) / (dD/E0) tells the two apart: about 1 on a softening branch (exactly 1 for a
// drop at fixed u), about 2 in Be's snap-back, at most 0.93 in the kept steps of Hoover Ce's D/2-band
// run (0.76 in the test beams), and 600-750 in its four steps down the secant (2881 -> 1447 N for 0.04 mJ, doc/validation.md). Only
// falling loads are judged: before the peak a rising load with little dissipation is the branch itself.
#include <cmath>

namespace mesofrac::coupling {

// Below this relative load change the test is not applied: the Newton tolerance alone moves the load
// by ~1e-4, which over a tiny prescribed dissipation would give any ratio.
inline constexpr double kSecantTestLoadChange = 0.01;

// The ratio r of a step from load0 (elastic energy elastic0) to load1 that dissipates `dissipation`.
inline double secantRatio(double load0, double load1, double dissipation, double elastic0) {
  return (std::fabs(load1 - load0) / std::fabs(load0)) / (dissipation / elastic0);
}

// True when the step is to be refused: the load fell by more than kSecantTestLoadChange and r > limit
// (limit 0: never).
inline bool isSecantJump(double load0, double load1, double dissipation, double elastic0, double limit) {
  if (!(limit > 0) || !(dissipation > 0) || !(elastic0 > 0) || load0 == 0) return false;
  const bool falls = std::fabs(load1) < std::fabs(load0);
  return falls && std::fabs(load1 - load0) > kSecantTestLoadChange * std::fabs(load0) &&
         secantRatio(load0, load1, dissipation, elastic0) > limit;
}

}  // namespace mesofrac::coupling
