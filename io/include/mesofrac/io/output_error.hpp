#pragma once
// The error of an output that cannot be written (a full disk, a read-only or failing file system).
#include <stdexcept>
#include <string>

namespace mesofrac::io {

/// Thrown when an output file cannot be written to disk (full, read-only, I/O error): a fault of
/// the environment, not of the input or the model (a study stops instead of recording its item as failed).
class OutputError : public std::runtime_error {
 public:
  /// `reports`: this rank prints the error (one line for all ranks); `everyRank`: every rank of the
  /// program has the same error (no rank waits elsewhere, so no abort is needed).
  explicit OutputError(const std::string& what, bool reports = true, bool everyRank = false)
      : std::runtime_error(what), reports_(reports), everyRank_(everyRank) {}
  bool reports() const { return reports_; }
  bool everyRank() const { return everyRank_; }

 private:
  bool reports_, everyRank_;
};

}  // namespace mesofrac::io
