#pragma once
// Nataf transformation: the correlation rho_Z of two standard normals Z1, Z2 that, mapped through
// X_i = F_i^{-1}(Phi(Z_i)), gives a target Pearson correlation rho_X.
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mesofrac/stochastic/distribution.hpp"

namespace mesofrac::stochastic {

/// The composite Gauss-Legendre rule used in each of the two dimensions (in standard normal space,
/// truncated at +-cut, panels split at the marginals' kinks). The defaults are converged: a rule
/// three times finer changes rho_X by less than 1e-12 (tested).
struct NatafQuadrature {
  double cut = 9.0;         // standard normal mass beyond 9 sigma: 2e-19
  double panelWidth = 1.5;  // in z
  int pointsPerPanel = 16;
};

class NatafPair {
 public:
  /// The marginals must outlive this object.
  NatafPair(const Distribution& first, const Distribution& second, NatafQuadrature quadrature = {});

  /// rho_X(rho_Z) by 2-D Gauss-Legendre quadrature, Z2 = rho Z1 + sqrt(1-rho^2) U, with the panels
  /// of both integrations split at the grafts' kinks (absolute accuracy about 1e-10).
  double marginalCorrelation(double gaussianCorrelation) const;

  /// rho_Z for a target rho_X, by safeguarded secant/bisection to |rho_X(rho_Z) - target| <= tol.
  /// Throws std::invalid_argument when the target lies outside the attainable range.
  double gaussianCorrelation(double marginalCorrelation, double tolerance = 1e-10) const;

  /// The attainable range of rho_X: [rho_X(-1), rho_X(1)].
  double minimumCorrelation() const { return rhoAtMinusOne_; }
  double maximumCorrelation() const { return rhoAtPlusOne_; }

 private:
  std::vector<double> zNodes1_, zWeights1_;  // outer rule for Z1 (weights include phi)
  std::vector<double> x1Centered_;           // (x1(z) - mean1)/std1 at the outer nodes
  const Distribution& second_;
  std::vector<double> kinks2_;
  double mean2_ = 0, std2_ = 1;
  double rhoAtMinusOne_ = -1, rhoAtPlusOne_ = 1;
  NatafQuadrature quadrature_;
};

/// rho_X -> rho_Z tabulated over [0, 1] (the range of a positive correlation function), with
/// monotone cubic interpolation between the nodes. Built for one marginal (both ends alike).
class NatafTable {
 public:
  NatafTable(const Distribution& marginal, int nodes = 201);

  /// rho_Z for rho_X in [0, 1] (interpolated; error below 1e-9 with 201 nodes).
  double gaussianCorrelation(double marginalCorrelation) const;
  /// rho_X for rho_Z in [0, 1] (the forward map, interpolated on the same nodes).
  double marginalCorrelation(double gaussianCorrelation) const;
  /// Largest |rho_Z - rho_X| over the table.
  double maximumCorrection() const;
  const std::vector<double>& marginalNodes() const { return rhoX_; }
  const std::vector<double>& gaussianNodes() const { return rhoZ_; }

 private:
  std::vector<double> rhoX_, rhoZ_, slope_, forwardSlope_;
};

/// A separable way to apply the Nataf correction to the kernel exp(-(d/l)^2): the Gaussian field
/// gets the lengths s * l, with the one factor s that minimises the largest deviation of the
/// correlation of H, rho_X(exp(-(d/(s l))^2)), from the target exp(-(d/l)^2) over all distances.
/// (An exact elementwise correction would not be separable.)
struct LengthScaleFit {
  double scale = 1;           // s
  double maxErrorBefore = 0;  // max_d |rho_H - target| with s = 1
  double maxErrorAfter = 0;   // the same with the fitted s
};
LengthScaleFit fitGaussianLengthScale(const NatafTable& table);

/// What correctCorrelationMatrix had to do to keep the matrix a valid correlation matrix.
struct CorrelationRepairReport {
  bool repaired = false;
  int negativeEigenvalues = 0;
  double smallestEigenvalue = 0;
  double discardedNegativeMass = 0;  // sum of |lambda| over the clipped eigenvalues
  double frobeniusChange = 0;        // ||R_repaired - R_corrected||_F
  std::string warning;               // empty when nothing was repaired
};

/// Applies the Nataf table elementwise (R_Z = table(R_X), unit diagonal) and, when the result is
/// not positive semi-definite, clips its negative eigenvalues and rescales to unit diagonal.
/// Never aborts; the report says what was changed.
Eigen::MatrixXd correctCorrelationMatrix(const Eigen::MatrixXd& marginalCorrelation, const NatafTable& table,
                                         CorrelationRepairReport* report);

/// The repair step alone: nearest positive semi-definite matrix by eigenvalue clipping, rescaled
/// to unit diagonal.
Eigen::MatrixXd repairCorrelationMatrix(const Eigen::MatrixXd& matrix, CorrelationRepairReport* report);

}  // namespace mesofrac::stochastic
