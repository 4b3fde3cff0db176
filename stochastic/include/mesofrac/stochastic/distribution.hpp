#pragma once
// A continuous univariate distribution, as the samplers and field transforms need it.
#include <string>
#include <vector>

namespace mesofrac::stochastic {

class Distribution {
 public:
  virtual ~Distribution() = default;

  virtual std::string name() const = 0;
  virtual double pdf(double x) const = 0;
  virtual double cdf(double x) const = 0;
  /// 1 - cdf(x), computed without cancellation in the upper tail.
  virtual double survival(double x) const = 0;
  /// The x with cdf(x) = u, u in [0, 1].
  virtual double quantile(double u) const = 0;
  /// The x with survival(x) = q: accurate where q is small (upper tail).
  virtual double quantileFromSurvival(double q) const = 0;
  virtual double mean() const = 0;
  virtual double variance() const = 0;

  /// Points z of the standard normal space where x(z) = F^{-1}(Phi(z)) is not smooth (a graft);
  /// quadratures split their panels there.
  virtual std::vector<double> standardNormalKinks() const { return {}; }

  /// The isoprobabilistic map x = F^{-1}(Phi(z)), using the tail that keeps precision.
  double fromStandardNormal(double z) const;

  /// The mean of X over the probability interval (uLo, uHi): (1/(uHi-uLo)) * integral of F^{-1}(u) du.
  /// The default integrates in standard normal space with Gauss-Legendre panels split at the kinks.
  virtual double meanOverProbabilityInterval(double uLo, double uHi) const;

  double standardDeviation() const;
};

class StandardNormalDistribution final : public Distribution {
 public:
  std::string name() const override { return "Standard Normal"; }
  double pdf(double x) const override;
  double cdf(double x) const override;
  double survival(double x) const override;
  double quantile(double u) const override;
  double quantileFromSurvival(double q) const override;
  double mean() const override { return 0.0; }
  double variance() const override { return 1.0; }
  /// Closed form: (phi(z_lo) - phi(z_hi)) / (uHi - uLo).
  double meanOverProbabilityInterval(double uLo, double uHi) const override;
};

}  // namespace mesofrac::stochastic
