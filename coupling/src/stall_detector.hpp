#pragma once
// The rule that says a Newton iteration has stalled: the smallest out-of-balance seen so far has not
// fallen below `factor` times the smallest seen `window` iterations earlier. The consistent tangent of
// a damaging lattice converges in a few iterations or not at all: when a contact flips between its
// loading and unloading branches from one iterate to the next, Newton cycles (the tiny notched beam:
// 2.8, 62, 2.8, 62, ...; or 5.3, 32, 4.1, 30, 7.1, 36, 4.9, ...), below the growth that NOX's
// stagnation test needs and often below the out-of-balance after the first iteration. Free of NOX,
// so that it can be tested on such sequences.
#include <limits>
#include <vector>

namespace mesofrac::coupling {

class StallDetector {
 public:
  explicit StallDetector(int window, double factor = 0.5) : window_(window), factor_(factor) {}

  // Records the out-of-balance after `iteration` Newton iterations (0: the predictor's; a repeated
  // iteration replaces the earlier value) and says whether the iteration has stalled.
  bool record(int iteration, double residual) {
    if (iteration < 0) return false;
    best_.resize(static_cast<std::size_t>(iteration) + 1, std::numeric_limits<double>::infinity());
    const double before = iteration > 0 ? best_[iteration - 1] : std::numeric_limits<double>::infinity();
    // A NaN never improves on the best (std::min would keep it or drop it by argument order).
    best_[iteration] = residual < before ? residual : before;
    stalled_ = window_ > 0 && iteration >= window_ && !(best_[iteration] <= factor_ * best_[iteration - window_]);
    return stalled_;
  }
  bool stalled() const { return stalled_; }
  int window() const { return window_; }
  int iterations() const { return static_cast<int>(best_.size()) - 1; }
  // The smallest out-of-balance so far, and the smallest up to `window` iterations before.
  double best() const { return best_.empty() ? std::numeric_limits<double>::infinity() : best_.back(); }
  double bestBeforeWindow() const {
    const int i = iterations() - window_;
    return i >= 0 ? best_[i] : std::numeric_limits<double>::infinity();
  }

 private:
  int window_;
  double factor_;
  std::vector<double> best_;  // best_[i]: the smallest out-of-balance after 0..i iterations
  bool stalled_ = false;
};

}  // namespace mesofrac::coupling
