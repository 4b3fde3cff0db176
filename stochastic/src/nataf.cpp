#include "mesofrac/stochastic/nataf.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesofrac/stochastic/gauss_quadrature.hpp"
#include "mesofrac/stochastic/standard_normal.hpp"

namespace mesofrac::stochastic {

namespace {
// Nodes and phi-weighted weights of a composite rule for integrals of g(z) phi(z) over [-cut, cut].
void normalRule(const NatafQuadrature& q, const std::vector<double>& kinks, std::vector<double>& nodes,
                std::vector<double>& weights) {
  compositeRule(panelBoundaries(-q.cut, q.cut, kinks, q.panelWidth), q.pointsPerPanel, nodes, weights);
  for (std::size_t i = 0; i < nodes.size(); ++i) weights[i] *= standard_normal::pdf(nodes[i]);
}

// Mean and standard deviation of x(z) = F^{-1}(Phi(z)) with the same rule the 2-D integral uses,
// so that rho_X(1) = 1 holds to round-off for equal marginals.
void quadratureMoments(const NatafQuadrature& q, const Distribution& d, double& mean, double& stdDev) {
  std::vector<double> nodes, weights;
  normalRule(q, d.standardNormalKinks(), nodes, weights);
  double s0 = 0, s1 = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    s0 += weights[i];
    s1 += weights[i] * d.fromStandardNormal(nodes[i]);
  }
  mean = s1 / s0;
  double s2 = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const double dx = d.fromStandardNormal(nodes[i]) - mean;
    s2 += weights[i] * dx * dx;
  }
  stdDev = std::sqrt(s2 / s0);
}
}  // namespace

NatafPair::NatafPair(const Distribution& first, const Distribution& second, NatafQuadrature quadrature)
    : second_(second), kinks2_(second.standardNormalKinks()), quadrature_(quadrature) {
  if (!(quadrature.cut > 0 && quadrature.panelWidth > 0 && quadrature.pointsPerPanel >= 1))
    throw std::invalid_argument("Nataf: the quadrature needs cut > 0, panel width > 0 and >= 1 point per panel");
  normalRule(quadrature_, first.standardNormalKinks(), zNodes1_, zWeights1_);
  double mean1, std1;
  quadratureMoments(quadrature_, first, mean1, std1);
  quadratureMoments(quadrature_, second, mean2_, std2_);
  x1Centered_.resize(zNodes1_.size());
  for (std::size_t i = 0; i < zNodes1_.size(); ++i)
    x1Centered_[i] = (first.fromStandardNormal(zNodes1_[i]) - mean1) / std1;
  rhoAtPlusOne_ = marginalCorrelation(1.0);
  rhoAtMinusOne_ = marginalCorrelation(-1.0);
}

double NatafPair::marginalCorrelation(double rho) const {
  if (!(rho >= -1 && rho <= 1)) throw std::invalid_argument("Nataf: rho_Z must lie in [-1, 1]");
  const double s = std::sqrt(std::max(0.0, 1 - rho * rho));
  std::vector<double> uNodes, uWeights;
  double total = 0, weightSum = 0;
  for (std::size_t i = 0; i < zNodes1_.size(); ++i) {
    const double z1 = zNodes1_[i];
    double inner;
    if (s == 0) {
      inner = (second_.fromStandardNormal(rho * z1) - mean2_) / std2_;
    } else {
      // The kink of x2 at z2 = k lies at u = (k - rho z1)/s: split the inner panels there.
      std::vector<double> uKinks;
      for (double k : kinks2_) uKinks.push_back((k - rho * z1) / s);
      normalRule(quadrature_, uKinks, uNodes, uWeights);
      inner = 0;
      double innerWeight = 0;
      for (std::size_t j = 0; j < uNodes.size(); ++j) {
        inner += uWeights[j] * (second_.fromStandardNormal(rho * z1 + s * uNodes[j]) - mean2_);
        innerWeight += uWeights[j];
      }
      inner /= innerWeight * std2_;
    }
    total += zWeights1_[i] * x1Centered_[i] * inner;
    weightSum += zWeights1_[i];
  }
  return total / weightSum;
}

double NatafPair::gaussianCorrelation(double target, double tolerance) const {
  if (!(target >= rhoAtMinusOne_ - tolerance && target <= rhoAtPlusOne_ + tolerance)) {
    std::ostringstream s;
    s << "Nataf: the correlation " << target << " cannot be reached by these marginals (attainable range ["
      << rhoAtMinusOne_ << ", " << rhoAtPlusOne_ << "])";
    throw std::invalid_argument(s.str());
  }
  // rho_X is increasing in rho_Z: bracket [-1, 1], secant steps kept inside the bracket.
  double lo = -1, hi = 1, fLo = rhoAtMinusOne_ - target, fHi = rhoAtPlusOne_ - target;
  if (std::fabs(fLo) <= tolerance) return -1;
  if (std::fabs(fHi) <= tolerance) return 1;
  double x = target;  // the Gaussian answer is an excellent first guess
  for (int iter = 0; iter < 100; ++iter) {
    const double f = marginalCorrelation(x) - target;
    if (std::fabs(f) <= tolerance) return x;
    if (f < 0) {
      lo = x;
      fLo = f;
    } else {
      hi = x;
      fHi = f;
    }
    double next = x - f * (hi - lo) / (fHi - fLo);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    x = next;
  }
  return x;
}

namespace {
// Cubic Hermite interpolation on nodes x with values y and slopes m.
double hermite(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& m, double at) {
  std::size_t i = static_cast<std::size_t>(std::upper_bound(x.begin(), x.end(), at) - x.begin());
  i = std::min(std::max<std::size_t>(i, 1), x.size() - 1) - 1;
  const double h = x[i + 1] - x[i], t = (at - x[i]) / h;
  const double h00 = (1 + 2 * t) * (1 - t) * (1 - t), h10 = t * (1 - t) * (1 - t);
  const double h01 = t * t * (3 - 2 * t), h11 = t * t * (t - 1);
  return h00 * y[i] + h10 * h * m[i] + h01 * y[i + 1] + h11 * h * m[i + 1];
}

// Fritsch-Carlson monotone slopes.
std::vector<double> monotoneSlopes(const std::vector<double>& x, const std::vector<double>& y) {
  const std::size_t n = x.size();
  std::vector<double> secant(n - 1), slope(n);
  for (std::size_t i = 0; i + 1 < n; ++i) secant[i] = (y[i + 1] - y[i]) / (x[i + 1] - x[i]);
  slope[0] = secant[0];
  slope[n - 1] = secant[n - 2];
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const double h0 = x[i] - x[i - 1], h1 = x[i + 1] - x[i];
    slope[i] = secant[i - 1] * secant[i] <= 0
                   ? 0
                   : (h0 + h1) * 3 / ((2 * h1 + h0) / secant[i - 1] + (h1 + 2 * h0) / secant[i]);
  }
  return slope;
}
}  // namespace

NatafTable::NatafTable(const Distribution& marginal, int nodes) {
  if (nodes < 3) throw std::invalid_argument("NatafTable: at least 3 nodes are needed");
  const NatafPair pair(marginal, marginal);
  // Tabulate the forward map at rho_Z nodes; the inverse is read off by interpolation.
  for (int i = 0; i < nodes; ++i) {
    const double rz = static_cast<double>(i) / (nodes - 1);
    rhoZ_.push_back(rz);
    rhoX_.push_back(i == 0 ? 0.0 : i == nodes - 1 ? 1.0 : pair.marginalCorrelation(rz));
  }
  slope_ = monotoneSlopes(rhoX_, rhoZ_);
  forwardSlope_ = monotoneSlopes(rhoZ_, rhoX_);
}


double NatafTable::marginalCorrelation(double rz) const {
  if (!(rz >= 0 && rz <= 1))
    throw std::invalid_argument("NatafTable: the correlation must lie in [0, 1], got " + std::to_string(rz));
  return hermite(rhoZ_, rhoX_, forwardSlope_, rz);
}

double NatafTable::gaussianCorrelation(double rx) const {
  if (!(rx >= 0 && rx <= 1))
    throw std::invalid_argument("NatafTable: the correlation must lie in [0, 1], got " + std::to_string(rx));
  return hermite(rhoX_, rhoZ_, slope_, rx);
}

double NatafTable::maximumCorrection() const {
  double m = 0;
  for (std::size_t i = 0; i < rhoX_.size(); ++i) m = std::max(m, std::fabs(rhoZ_[i] - rhoX_[i]));
  return m;
}

LengthScaleFit fitGaussianLengthScale(const NatafTable& table) {
  // Deviation over r = (d/l)^2 in [0, 12] (beyond, both correlations are below 1e-5).
  auto maxError = [&](double s) {
    double worst = 0;
    for (int i = 1; i <= 600; ++i) {
      const double r = 12.0 * i / 600;
      worst = std::max(worst, std::fabs(table.marginalCorrelation(std::exp(-r / (s * s))) - std::exp(-r)));
    }
    return worst;
  };
  LengthScaleFit fit;
  fit.maxErrorBefore = maxError(1.0);
  // The grafted marginal lowers correlations, so s >= 1; golden-section search on [1, 1.05].
  double lo = 1.0, hi = 1.05;
  const double g = 0.5 * (std::sqrt(5.0) - 1);
  double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo), f1 = maxError(x1), f2 = maxError(x2);
  for (int it = 0; it < 60; ++it) {
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = maxError(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = maxError(x2);
    }
  }
  fit.scale = 0.5 * (lo + hi);
  fit.maxErrorAfter = maxError(fit.scale);
  if (fit.maxErrorAfter > fit.maxErrorBefore) {
    fit.scale = 1;
    fit.maxErrorAfter = fit.maxErrorBefore;
  }
  return fit;
}

Eigen::MatrixXd repairCorrelationMatrix(const Eigen::MatrixXd& matrix, CorrelationRepairReport* report) {
  CorrelationRepairReport r;
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(matrix);
  Eigen::VectorXd lambda = eig.eigenvalues();
  r.smallestEigenvalue = lambda.minCoeff();
  Eigen::MatrixXd out = matrix;
  if (r.smallestEigenvalue < 0) {
    for (Eigen::Index i = 0; i < lambda.size(); ++i)
      if (lambda[i] < 0) {
        ++r.negativeEigenvalues;
        r.discardedNegativeMass += -lambda[i];
        lambda[i] = 0;
      }
    out = eig.eigenvectors() * lambda.asDiagonal() * eig.eigenvectors().transpose();
    const Eigen::VectorXd scale = out.diagonal().cwiseSqrt().cwiseInverse();
    out = scale.asDiagonal() * out * scale.asDiagonal();
    out = 0.5 * (out + out.transpose());
    out.diagonal().setOnes();
    r.repaired = true;
    r.frobeniusChange = (out - matrix).norm();
    std::ostringstream s;
    s << "correlation matrix of size " << matrix.rows() << " was not positive semi-definite: "
      << r.negativeEigenvalues << " negative eigenvalues (smallest " << r.smallestEigenvalue
      << ", total mass " << r.discardedNegativeMass << ") clipped to zero; Frobenius change " << r.frobeniusChange;
    r.warning = s.str();
  }
  if (report) *report = r;
  return out;
}

Eigen::MatrixXd correctCorrelationMatrix(const Eigen::MatrixXd& marginal, const NatafTable& table,
                                         CorrelationRepairReport* report) {
  Eigen::MatrixXd gaussian(marginal.rows(), marginal.cols());
  for (Eigen::Index j = 0; j < marginal.cols(); ++j)
    for (Eigen::Index i = 0; i < marginal.rows(); ++i)
      gaussian(i, j) = i == j ? 1.0 : table.gaussianCorrelation(marginal(i, j));
  return repairCorrelationMatrix(gaussian, report);
}

}  // namespace mesofrac::stochastic
