#pragma once
// Latin Hypercube Sampling: N samples of K variables, each variable's N values taken one per
// equiprobable stratum and paired by independent random permutations.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mesofrac/stochastic/distribution.hpp"
#include "mesofrac/stochastic/random_engine.hpp"

namespace mesofrac::stochastic {

/// Which value represents stratum i = [i/N, (i+1)/N):
///  - Random: F^{-1}(u), u uniform in the stratum (unbiased variance);
///  - Median: F^{-1}((i + 1/2)/N) (LHS-median);
///  - Mean:   N * integral of F^{-1}(u) over the stratum (LHS-mean, EVSB 2015; exact mean).
enum class StratumRule { Random, Median, Mean };

StratumRule stratumRuleFromName(const std::string& name);  // "random", "median", "mean"
std::string stratumRuleName(StratumRule rule);

/// The N stratum values of one variable in increasing order (Random draws from the engine).
std::vector<double> stratumValues(const Distribution& marginal, int samples, StratumRule rule, RandomEngine& engine);

/// An N x K design (row = sample, column = variable). Column k uses marginals[k] (or marginals[0]
/// for every column when one is given); the columns are independently shuffled.
Eigen::MatrixXd latinHypercubeSample(const std::vector<const Distribution*>& marginals, int samples, int variables,
                                     StratumRule rule, RandomEngine& engine);

}  // namespace mesofrac::stochastic
