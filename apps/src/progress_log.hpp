#pragma once
// The progress a `mesofrac run` prints on rank 0: one line about the model, one per accepted step
// (control, load, Newton and Krylov iterations, cut-backs, time and the estimated time left), the
// analysis's notes and warnings, and a summary at the end.
#include <ostream>

#include "mesofrac/coupling/fracture_observer.hpp"
#include "mesofrac/coupling/fracture_run_settings.hpp"
#include "mpi_context.hpp"

namespace mesofrac::app {

class ProgressLog : public coupling::FractureObserver {
 public:
  ProgressLog(const coupling::FractureRunSettings& settings, const MpiContext& mpi, std::ostream& out)
      : settings_(settings), root_(mpi.root()), ranks_(mpi.size), out_(out) {}

  void started(const coupling::FractureRunResult& result) override;
  void stepAccepted(const coupling::FractureRunResult& result, const coupling::StepReport& report) override;
  void message(const std::string& line) override;
  void finished(const coupling::FractureRunResult& result) override;

  /// "12 s", "3.4 min", "2.1 h".
  static std::string duration(double seconds);

 private:
  const coupling::FractureRunSettings& settings_;
  const bool root_;
  const int ranks_;
  std::ostream& out_;
};

}  // namespace mesofrac::app
