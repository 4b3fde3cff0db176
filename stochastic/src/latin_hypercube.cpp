#include "mesofrac/stochastic/latin_hypercube.hpp"

#include <stdexcept>

namespace mesofrac::stochastic {

StratumRule stratumRuleFromName(const std::string& name) {
  if (name == "random") return StratumRule::Random;
  if (name == "median") return StratumRule::Median;
  if (name == "mean") return StratumRule::Mean;
  throw std::invalid_argument("unknown LHS stratum rule '" + name + "' (allowed: random, median, mean)");
}

std::string stratumRuleName(StratumRule rule) {
  switch (rule) {
    case StratumRule::Random: return "random";
    case StratumRule::Median: return "median";
    case StratumRule::Mean: return "mean";
  }
  return "?";
}

std::vector<double> stratumValues(const Distribution& marginal, int samples, StratumRule rule, RandomEngine& engine) {
  if (samples < 1) throw std::invalid_argument("LHS: the number of samples must be >= 1");
  std::vector<double> values(static_cast<std::size_t>(samples));
  const double n = samples;
  for (int i = 0; i < samples; ++i) {
    const double lo = i / n, hi = (i + 1) / n;
    double& v = values[static_cast<std::size_t>(i)];
    switch (rule) {
      case StratumRule::Random: {
        const double w = engine.uniformOpen();
        const double u = (i + w) / n, q = (samples - i - w) / n;
        v = u <= 0.5 ? marginal.quantile(u) : marginal.quantileFromSurvival(q);
        break;
      }
      case StratumRule::Median: {
        const double u = (i + 0.5) / n;
        v = u <= 0.5 ? marginal.quantile(u) : marginal.quantileFromSurvival((samples - i - 0.5) / n);
        break;
      }
      case StratumRule::Mean: v = marginal.meanOverProbabilityInterval(lo, hi); break;
    }
  }
  return values;
}

Eigen::MatrixXd latinHypercubeSample(const std::vector<const Distribution*>& marginals, int samples, int variables,
                                     StratumRule rule, RandomEngine& engine) {
  if (marginals.empty() || (marginals.size() != 1 && static_cast<int>(marginals.size()) != variables))
    throw std::invalid_argument("LHS: give one marginal or one per variable");
  Eigen::MatrixXd design(samples, variables);
  std::vector<double> shared;
  if (marginals.size() == 1 && rule != StratumRule::Random) shared = stratumValues(*marginals[0], samples, rule, engine);
  for (int k = 0; k < variables; ++k) {
    const std::vector<double> values = shared.empty()
        ? stratumValues(*marginals[marginals.size() == 1 ? 0 : static_cast<std::size_t>(k)], samples, rule, engine)
        : shared;
    const std::vector<int> order = engine.permutation(samples);
    for (int i = 0; i < samples; ++i) design(i, k) = values[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
  }
  return design;
}

}  // namespace mesofrac::stochastic
