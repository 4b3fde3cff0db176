#pragma once
// Evaluates EOLE realizations of a separable field at arbitrary points through the separable
// structure: per point, three small 1-D projections q_d = Phi_d^T c_d(x_d) / sqrt(lambda_d), the
// feature f_k = q_x[a_k] q_y[b_k] q_z[c_k] of every mode, and G(x) = sum_k xi_k f_k(x) for all
// realizations at once (a matrix product over blocks of points).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "mesofrac/stochastic/separable_eole.hpp"

namespace mesofrac::stochastic {

class EoleEvaluator {
 public:
  /// Points are processed in blocks of this size; the last block is padded, so the arithmetic for
  /// a point does not depend on how many points are evaluated with it (same result on any rank).
  static constexpr int kBlockSize = 64;

  /// The decomposition must outlive the evaluator. With normalizeVariance the Gaussian values are
  /// divided by the EOLE standard deviation at the point, so their variance is exactly 1.
  EoleEvaluator(const SeparableEoleDecomposition& decomposition, bool normalizeVariance);

  /// Gaussian field values: a (points x R) matrix for coefficients of shape (M x R).
  Eigen::MatrixXd evaluate(const std::vector<std::array<double, 3>>& points, const Eigen::MatrixXd& coefficients) const;

  /// EOLE variance sum_k f_k(x)^2 at each point (before any normalisation).
  Eigen::VectorXd variance(const std::vector<std::array<double, 3>>& points) const;

 private:
  // Fills the feature block F (kBlockSize x M) for points [begin, begin + kBlockSize) (padded).
  void features(const std::vector<std::array<double, 3>>& points, std::size_t begin, Eigen::MatrixXd& f) const;

  const SeparableEoleDecomposition& decomposition_;
  bool normalizeVariance_;
  std::array<Eigen::MatrixXd, 3> scaledVectors_;  // Phi_d diag(1/sqrt(lambda_d)), n_d x m_d
  std::vector<std::array<int, 3>> modeIndex_;
};

}  // namespace mesofrac::stochastic
