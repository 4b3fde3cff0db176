#pragma once
// NOX convergence test of the step's equilibrium: the out-of-balance force on the free equations
// and the control constraint's residual, both relative to the applied load, below the tolerance.
// The start of the iteration passes only when it was asked to (`acceptStart`).
#include <NOX_Solver_Generic.H>
#include <NOX_StatusTest_Generic.H>

#include <ostream>

#include "bordered_group.hpp"

namespace mesofrac::coupling {

class BalanceStatusTest : public NOX::StatusTest::Generic {
 public:
  BalanceStatusTest(double tolerance, bool acceptStart) : tolerance_(tolerance), acceptStart_(acceptStart) {}

  NOX::StatusTest::StatusType checkStatus(const NOX::Solver::Generic& solver, NOX::StatusTest::CheckType) override {
    const auto& group = dynamic_cast<const BorderedGroup&>(solver.getSolutionGroup());
    status_ = NOX::StatusTest::Unconverged;
    // At least one Newton step from the committed state, which must never pass for the new target,
    // however small the increment, or the path would stand still. A predictor that satisfies the
    // constraint by construction (energy release) may pass as it is.
    if (!group.isF() || (solver.getNumIterations() == 0 && !acceptStart_)) return status_;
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
  bool acceptStart_;
  double residual_ = 0;
  NOX::StatusTest::StatusType status_ = NOX::StatusTest::Unevaluated;
};

}  // namespace mesofrac::coupling
