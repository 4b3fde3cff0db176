#pragma once
// How a FractureAnalysis reports while it runs: a program that logs progress, writes files or
// stops early at its own criteria implements the calls it needs. Every call is made on every rank
// with the same arguments (collective data is gathered first), so an observer decides itself
// which rank prints or writes.
#include <string>
#include <vector>

#include "mesofrac/coupling/fracture_history.hpp"

namespace mesofrac::coupling {

/// How the accepted step got there.
struct StepReport {
  StepOutcome outcome;        // its Newton iteration (iterations, stall rescue, secant fallback, ...)
  int cutbacks = 0;           // failed attempts before it
  bool energyRelease = false; // it prescribed its dissipated energy
  bool postPeak = false;      // its load is below the largest so far
};

class FractureObserver {
 public:
  virtual ~FractureObserver() = default;
  /// The model is built: counts and set-up time are in `result` (history empty, or that of the
  /// checkpoint a resumed run continues).
  virtual void started(const FractureRunResult& result) {}
  /// A step was accepted: its row is result.history.back() (step 0: the self-weight).
  virtual void stepAccepted(const FractureRunResult& result, const StepReport& report) {}
  /// A state was saved: result.states.back().
  virtual void stateSaved(const FractureRunResult& result) {}
  /// Every RunOutputSettings::checkpointInterval steps: what a resumed run needs, with the result so far.
  virtual void checkpointDue(const FractureRunResult& result, const FractureCheckpoint& checkpoint) {}
  /// A warning or note, one line without a prefix ("warning: ..." for warnings).
  virtual void message(const std::string& line) {}
  /// The run ended (result.status says how).
  virtual void finished(const FractureRunResult& result) {}
};

/// Passes every call on to several observers, in order.
class ObserverChain : public FractureObserver {
 public:
  explicit ObserverChain(std::vector<FractureObserver*> observers) : observers_(std::move(observers)) {}
  void started(const FractureRunResult& r) override { for (auto* o : observers_) o->started(r); }
  void stepAccepted(const FractureRunResult& r, const StepReport& s) override { for (auto* o : observers_) o->stepAccepted(r, s); }
  void stateSaved(const FractureRunResult& r) override { for (auto* o : observers_) o->stateSaved(r); }
  void checkpointDue(const FractureRunResult& r, const FractureCheckpoint& c) override { for (auto* o : observers_) o->checkpointDue(r, c); }
  void message(const std::string& line) override { for (auto* o : observers_) o->message(line); }
  void finished(const FractureRunResult& r) override { for (auto* o : observers_) o->finished(r); }

 private:
  std::vector<FractureObserver*> observers_;
};

}  // namespace mesofrac::coupling
