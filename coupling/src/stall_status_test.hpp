#pragma once
// NOX test that gives up a Newton iteration which has stalled (StallDetector: its smallest
// out-of-balance did not halve in the last `window` iterations). Meant for the consistent tangent,
// whose cycling attempts would otherwise run to Tangent Iterations (on Hoover Ca ~30 s each). If
// asked to, it keeps the best iterate, from which the path following may go on with a line search.
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Generic.H>

#include <Eigen/Core>
#include <ostream>

#include "bordered_group.hpp"
#include "stall_detector.hpp"

namespace mesofrac::coupling {

class StallStatusTest : public NOX::StatusTest::Generic {
 public:
  StallStatusTest(int window, bool keepBest) : detector_(window), keepBest_(keepBest) {}

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver, NOX::StatusTest::CheckType) override {
    const auto& group = dynamic_cast<const BorderedGroup&>(solver.getSolutionGroup());
    status_ = NOX::StatusTest::Unconverged;
    if (!group.isF()) return status_;
    const double residual = group.relativeOutOfBalance();
    if (keepBest_ && residual < detector_.best()) {
      bestQ_ = group.x().q();
      bestLambda_ = group.x().lambda();
    }
    if (detector_.record(solver.getNumIterations(), residual)) status_ = NOX::StatusTest::Failed;
    return status_;
  }
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override {
    for (int i = 0; i < indent; ++i) stream << ' ';
    return stream << status_ << " smallest out-of-balance " << detector_.best() << " below half of "
                  << detector_.bestBeforeWindow() << " (" << detector_.window() << " iterations before)\n";
  }
  const StallDetector& detector() const { return detector_; }
  // The iterate with the smallest out-of-balance (empty before the first finite one, or if not kept).
  const Eigen::VectorXd& bestQ() const { return bestQ_; }
  double bestLambda() const { return bestLambda_; }

 private:
  StallDetector detector_;
  bool keepBest_;
  Eigen::VectorXd bestQ_;
  double bestLambda_ = 0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace mesofrac::coupling
