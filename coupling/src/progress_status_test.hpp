#pragma once
// NOX test that gives up a Newton iteration which is not getting anywhere: Failed when the
// out-of-balance after `checkIteration` iterations is not below the one after the first. Meant for
// the consistent tangent, which converges in a few iterations or not at all: its failing attempts
// wander (0.03 -> 0.8 -> 2.9 -> 0.65 -> 2.1 on a Hoover Ca beam) or cycle, below the growth that
// NOX's stagnation test needs, and would otherwise run to Tangent Iterations.
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Generic.H>

#include <ostream>

#include "bordered_group.hpp"

namespace mesofrac::coupling {

class ProgressStatusTest : public NOX::StatusTest::Generic {
 public:
  explicit ProgressStatusTest(int checkIteration) : checkIteration_(checkIteration) {}

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver, NOX::StatusTest::CheckType) override {
    const auto& group = dynamic_cast<const BorderedGroup&>(solver.getSolutionGroup());
    const int iteration = solver.getNumIterations();
    status_ = NOX::StatusTest::Unconverged;
    if (!group.isF()) return status_;
    const double residual = group.relativeOutOfBalance();
    if (iteration == 1) first_ = residual;
    if (iteration == checkIteration_) {
      atCheck_ = residual;
      if (!(residual < first_)) status_ = NOX::StatusTest::Failed;
    }
    return status_;
  }
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override {
    for (int i = 0; i < indent; ++i) stream << ' ';
    return stream << status_ << " out-of-balance after " << checkIteration_ << " iterations below that after the first (" << first_
                  << ")\n";
  }
  double first() const { return first_; }
  double atCheck() const { return atCheck_; }
  int checkIteration() const { return checkIteration_; }

 private:
  int checkIteration_;
  double first_ = 0, atCheck_ = 0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace mesofrac::coupling
