#pragma once
// NOX convergence test of the step's equilibrium: the out-of-balance force on the free equations
// and the control constraint's residual, both relative to the applied load, below the tolerance.
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Generic.H>

#include <ostream>

#include "bordered_group.hpp"

namespace mesofrac::coupling {

class BalanceStatusTest : public NOX::StatusTest::Generic {
 public:
  explicit BalanceStatusTest(double tolerance) : tolerance_(tolerance) {}

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver, NOX::StatusTest::CheckType) override {
    const auto& group = dynamic_cast<const BorderedGroup&>(solver.getSolutionGroup());
    status_ = NOX::StatusTest::Unconverged;
    // At least one Newton step: the start (the committed state) must never pass for the new
    // target, however small the increment, or the path would stand still.
    if (!group.isF() || solver.getNumIterations() == 0) return status_;
    residual_ = group.relativeOutOfBalance();
    if (residual_ <= tolerance_) status_ = NOX::StatusTest::Converged;
    return status_;
  }
  NOX::StatusTest::StatusType getStatus() const override { return status_; }
  std::ostream& print(std::ostream& stream, int indent = 0) const override {
    for (int i = 0; i < indent; ++i) stream << ' ';
    return stream << status_ << " relative out-of-balance " << residual_ << " < " << tolerance_ << "\n";
  }
  double residual() const { return residual_; }

 private:
  double tolerance_;
  double residual_ = 0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace mesofrac::coupling
