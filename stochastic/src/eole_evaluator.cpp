#include "mesofrac/stochastic/eole_evaluator.hpp"

#include <cmath>
#include <stdexcept>

namespace mesofrac::stochastic {

EoleEvaluator::EoleEvaluator(const SeparableEoleDecomposition& decomposition, bool normalizeVariance)
    : decomposition_(decomposition), normalizeVariance_(normalizeVariance) {
  for (int d = 0; d < 3; ++d) {
    const AxisFactor& a = decomposition.axis(d);
    const int used = decomposition.usedAxisModes()[static_cast<std::size_t>(d)];
    scaledVectors_[static_cast<std::size_t>(d)] =
        a.eigenvectors.leftCols(used) * a.eigenvalues.head(used).cwiseSqrt().cwiseInverse().asDiagonal();
  }
  for (const auto& m : decomposition.modes()) modeIndex_.push_back(m.axisIndex);
}

void EoleEvaluator::features(const std::vector<std::array<double, 3>>& points, std::size_t begin,
                             Eigen::MatrixXd& f) const {
  const std::size_t count = points.size();
  std::array<Eigen::MatrixXd, 3> q;
  for (int d = 0; d < 3; ++d) {
    const AxisFactor& a = decomposition_.axis(d);
    const Eigen::MatrixXd& phi = scaledVectors_[static_cast<std::size_t>(d)];
    if (a.degenerate) {
      q[static_cast<std::size_t>(d)] = Eigen::MatrixXd::Ones(kBlockSize, 1);
      continue;
    }
    const Eigen::Index n = a.coordinates.size();
    Eigen::MatrixXd kernel(kBlockSize, n);
    const double invLength = 1.0 / a.correlationLength;
    for (int p = 0; p < kBlockSize; ++p) {
      const std::size_t idx = std::min(begin + static_cast<std::size_t>(p), count - 1);  // pad with the last point
      const double x = points[idx][static_cast<std::size_t>(d)];
      for (Eigen::Index i = 0; i < n; ++i) {
        const double r = (x - a.coordinates[i]) * invLength;
        kernel(p, i) = std::exp(-r * r);
      }
    }
    q[static_cast<std::size_t>(d)] = kernel * phi;
  }
  for (std::size_t k = 0; k < modeIndex_.size(); ++k) {
    const auto& m = modeIndex_[k];
    f.col(static_cast<Eigen::Index>(k)) =
        q[0].col(m[0]).cwiseProduct(q[1].col(m[1])).cwiseProduct(q[2].col(m[2]));
  }
}

Eigen::MatrixXd EoleEvaluator::evaluate(const std::vector<std::array<double, 3>>& points,
                                        const Eigen::MatrixXd& coefficients) const {
  if (static_cast<std::size_t>(coefficients.rows()) != modeIndex_.size())
    throw std::invalid_argument("EOLE evaluation: the coefficient matrix must have one row per mode (" +
                                std::to_string(modeIndex_.size()) + "), got " + std::to_string(coefficients.rows()));
  const Eigen::Index realizations = coefficients.cols();
  Eigen::MatrixXd values(static_cast<Eigen::Index>(points.size()), realizations);
  Eigen::MatrixXd f(kBlockSize, static_cast<Eigen::Index>(modeIndex_.size()));
  Eigen::MatrixXd block(kBlockSize, realizations);
  for (std::size_t begin = 0; begin < points.size(); begin += kBlockSize) {
    features(points, begin, f);
    block.noalias() = f * coefficients;
    if (normalizeVariance_) {
      const Eigen::VectorXd scale = f.rowwise().squaredNorm().cwiseSqrt().cwiseInverse();
      block = scale.asDiagonal() * block;
    }
    const auto rows = static_cast<Eigen::Index>(std::min<std::size_t>(kBlockSize, points.size() - begin));
    values.middleRows(static_cast<Eigen::Index>(begin), rows) = block.topRows(rows);
  }
  return values;
}

Eigen::VectorXd EoleEvaluator::variance(const std::vector<std::array<double, 3>>& points) const {
  Eigen::VectorXd out(static_cast<Eigen::Index>(points.size()));
  Eigen::MatrixXd f(kBlockSize, static_cast<Eigen::Index>(modeIndex_.size()));
  for (std::size_t begin = 0; begin < points.size(); begin += kBlockSize) {
    features(points, begin, f);
    const Eigen::VectorXd v = f.rowwise().squaredNorm();
    const auto rows = static_cast<Eigen::Index>(std::min<std::size_t>(kBlockSize, points.size() - begin));
    out.segment(static_cast<Eigen::Index>(begin), rows) = v.head(rows);
  }
  return out;
}

}  // namespace mesofrac::stochastic
