#pragma once
// NOX test that gives up a Newton iteration which has stalled (StallDetector: its smallest
// out-of-balance did not halve in the last `window` iterations). Meant for the consistent tangent,
// whose cycling attempts would otherwise run to Tangent Iterations (on Hoover Ca ~30 s each).
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Generic.H>

#include <ostream>

#include "bordered_group.hpp"
#include "stall_detector.hpp"

namespace mesofrac::coupling {

class StallStatusTest : public NOX::StatusTest::Generic {
 public:
  explicit StallStatusTest(int window) : detector_(window) {}

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver, NOX::StatusTest::CheckType) override {
    const auto& group = dynamic_cast<const BorderedGroup&>(solver.getSolutionGroup());
    status_ = NOX::StatusTest::Unconverged;
    if (!group.isF()) return status_;
    if (detector_.record(solver.getNumIterations(), group.relativeOutOfBalance())) status_ = NOX::StatusTest::Failed;
    return status_;
  }
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override {
    for (int i = 0; i < indent; ++i) stream << ' ';
    return stream << status_ << " smallest out-of-balance " << detector_.best() << " below half of "
                  << detector_.bestBeforeWindow() << " (" << detector_.window() << " iterations before)\n";
  }
  const StallDetector& detector() const { return detector_; }

 private:
  StallDetector detector_;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace mesofrac::coupling
