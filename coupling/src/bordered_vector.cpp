#include "bordered_vector.hpp"

#include <cmath>
#include <random>

namespace mesofrac::coupling {

NOX::Abstract::Vector& BorderedVector::init(double gamma) {
  q_.setConstant(gamma);
  lambda_ = gamma;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::random(bool useSeed, int seed) {
  // The same on every rank (the vector is replicated): a fixed generator, never the clock.
  std::mt19937_64 generator(useSeed ? static_cast<unsigned>(seed) : 20150101u);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (Eigen::Index i = 0; i < q_.size(); ++i) q_[i] = uniform(generator);
  lambda_ = uniform(generator);
  return *this;
}

NOX::Abstract::Vector& BorderedVector::abs(const NOX::Abstract::Vector& y) {
  q_ = of(y).q_.cwiseAbs();
  lambda_ = std::fabs(of(y).lambda_);
  return *this;
}

NOX::Abstract::Vector& BorderedVector::operator=(const NOX::Abstract::Vector& y) {
  q_ = of(y).q_;
  lambda_ = of(y).lambda_;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::reciprocal(const NOX::Abstract::Vector& y) {
  q_ = of(y).q_.cwiseInverse();
  lambda_ = 1.0 / of(y).lambda_;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::scale(double gamma) {
  q_ *= gamma;
  lambda_ *= gamma;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::scale(const NOX::Abstract::Vector& a) {
  q_ = q_.cwiseProduct(of(a).q_);
  lambda_ *= of(a).lambda_;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::update(double alpha, const NOX::Abstract::Vector& a, double gamma) {
  q_ = alpha * of(a).q_ + gamma * q_;
  lambda_ = alpha * of(a).lambda_ + gamma * lambda_;
  return *this;
}

NOX::Abstract::Vector& BorderedVector::update(double alpha, const NOX::Abstract::Vector& a, double beta,
                                              const NOX::Abstract::Vector& b, double gamma) {
  q_ = alpha * of(a).q_ + beta * of(b).q_ + gamma * q_;
  lambda_ = alpha * of(a).lambda_ + beta * of(b).lambda_ + gamma * lambda_;
  return *this;
}

Teuchos::RCP<NOX::Abstract::Vector> BorderedVector::clone(NOX::CopyType type) const {
  if (type == NOX::ShapeCopy) return Teuchos::rcp(new BorderedVector(Eigen::VectorXd::Zero(q_.size()), 0.0));
  return Teuchos::rcp(new BorderedVector(q_, lambda_));
}

double BorderedVector::norm(NOX::Abstract::Vector::NormType type) const {
  switch (type) {
    case NOX::Abstract::Vector::OneNorm: return q_.lpNorm<1>() + std::fabs(lambda_);
    case NOX::Abstract::Vector::MaxNorm: return std::max(q_.size() ? q_.lpNorm<Eigen::Infinity>() : 0.0, std::fabs(lambda_));
    default: return std::sqrt(q_.squaredNorm() + lambda_ * lambda_);
  }
}

double BorderedVector::norm(const NOX::Abstract::Vector& weights) const {
  const BorderedVector& w = of(weights);
  return std::sqrt(q_.cwiseProduct(q_).dot(w.q_) + lambda_ * lambda_ * w.lambda_);
}

double BorderedVector::innerProduct(const NOX::Abstract::Vector& y) const { return q_.dot(of(y).q_) + lambda_ * of(y).lambda_; }

}  // namespace mesofrac::coupling
