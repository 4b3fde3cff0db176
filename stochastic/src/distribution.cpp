#include "mesofrac/stochastic/distribution.hpp"

#include <cmath>

#include "mesofrac/stochastic/gauss_quadrature.hpp"
#include "mesofrac/stochastic/standard_normal.hpp"

namespace mesofrac::stochastic {

namespace {
// Beyond |z| = 10 the standard normal mass is below 1e-23: negligible for any mean.
constexpr double kStandardNormalCut = 10.0;
}  // namespace

double Distribution::fromStandardNormal(double z) const {
  return z <= 0 ? quantile(standard_normal::cdf(z)) : quantileFromSurvival(standard_normal::survival(z));
}

double Distribution::standardDeviation() const { return std::sqrt(variance()); }

double Distribution::meanOverProbabilityInterval(double uLo, double uHi) const {
  const double zLo = std::max(standard_normal::quantile(uLo), -kStandardNormalCut);
  const double zHi = std::min(standard_normal::quantile(uHi), kStandardNormalCut);
  std::vector<double> nodes, weights;
  compositeRule(panelBoundaries(zLo, zHi, standardNormalKinks(), 0.25), 20, nodes, weights);
  double sum = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i)
    sum += weights[i] * fromStandardNormal(nodes[i]) * standard_normal::pdf(nodes[i]);
  return sum / (uHi - uLo);
}

double StandardNormalDistribution::pdf(double x) const { return standard_normal::pdf(x); }
double StandardNormalDistribution::cdf(double x) const { return standard_normal::cdf(x); }
double StandardNormalDistribution::survival(double x) const { return standard_normal::survival(x); }
double StandardNormalDistribution::quantile(double u) const { return standard_normal::quantile(u); }
double StandardNormalDistribution::quantileFromSurvival(double q) const { return -standard_normal::quantile(q); }

double StandardNormalDistribution::meanOverProbabilityInterval(double uLo, double uHi) const {
  const double zLo = standard_normal::quantile(uLo);
  const double zHi = standard_normal::quantile(uHi);
  const double pLo = std::isfinite(zLo) ? standard_normal::pdf(zLo) : 0.0;
  const double pHi = std::isfinite(zHi) ? standard_normal::pdf(zHi) : 0.0;
  return (pLo - pHi) / (uHi - uLo);
}

}  // namespace mesofrac::stochastic
