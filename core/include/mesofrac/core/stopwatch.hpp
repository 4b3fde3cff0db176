#pragma once
// Wall-clock seconds since a moment: the one timing helper of mesofrac (set-up and run times in
// result files, solver statistics, progress lines).
#include <chrono>

namespace mesofrac::core {

class Stopwatch {
 public:
  Stopwatch() : start_(std::chrono::steady_clock::now()) {}
  /// Seconds since construction or the last restart().
  double seconds() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count(); }
  void restart() { start_ = std::chrono::steady_clock::now(); }

 private:
  std::chrono::steady_clock::time_point start_;
};

}  // namespace mesofrac::core
