#pragma once
// A NOX vector for the bordered equilibrium problem: the displacements q (a system vector,
// replicated on every rank like all system vectors of LinearSystem) and the load factor lambda.
// Because every rank holds all of it, the vector operations are local and give the same result
// on every rank; no communication is needed.
#include <NOX_Abstract_Vector.H>

#include <Eigen/Core>

namespace mesofrac::coupling {

class BorderedVector : public NOX::Abstract::Vector {
 public:
  BorderedVector(Eigen::VectorXd q, double lambda) : q_(std::move(q)), lambda_(lambda) {}
  BorderedVector(const BorderedVector& y) : NOX::Abstract::Vector(), q_(y.q_), lambda_(y.lambda_) {}
  BorderedVector& operator=(const BorderedVector& y) {
    q_ = y.q_;
    lambda_ = y.lambda_;
    return *this;
  }

  Eigen::VectorXd& q() { return q_; }
  const Eigen::VectorXd& q() const { return q_; }
  double& lambda() { return lambda_; }
  double lambda() const { return lambda_; }

  NOX::Abstract::Vector& init(double gamma) override;
  NOX::Abstract::Vector& random(bool useSeed = false, int seed = 1) override;
  NOX::Abstract::Vector& abs(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& operator=(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& reciprocal(const NOX::Abstract::Vector& y) override;
  NOX::Abstract::Vector& scale(double gamma) override;
  NOX::Abstract::Vector& scale(const NOX::Abstract::Vector& a) override;
  NOX::Abstract::Vector& update(double alpha, const NOX::Abstract::Vector& a, double gamma = 0.0) override;
  NOX::Abstract::Vector& update(double alpha, const NOX::Abstract::Vector& a, double beta, const NOX::Abstract::Vector& b,
                                double gamma = 0.0) override;
  Teuchos::RCP<NOX::Abstract::Vector> clone(NOX::CopyType type = NOX::DeepCopy) const override;
  double norm(NOX::Abstract::Vector::NormType type = NOX::Abstract::Vector::TwoNorm) const override;
  double norm(const NOX::Abstract::Vector& weights) const override;
  double innerProduct(const NOX::Abstract::Vector& y) const override;
  NOX::size_type length() const override { return static_cast<NOX::size_type>(q_.size() + 1); }

 private:
  static const BorderedVector& of(const NOX::Abstract::Vector& v) { return dynamic_cast<const BorderedVector&>(v); }

  Eigen::VectorXd q_;
  double lambda_ = 0;
};

}  // namespace mesofrac::coupling
