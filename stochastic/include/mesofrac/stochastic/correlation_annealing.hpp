#pragma once
// Correlation control of a sample by simulated annealing (Vorechovsky & Novak 2009): the values of
// each variable are kept, only their order changes. A move swaps two samples of one variable; the
// objective is the p-norm of the difference between the sample correlation and a target matrix
// (p = 2: the rms norm; larger even p push down the largest entry, approaching the max norm).
// The annealing is followed by a steepest descent and, optionally, rounds of iterated descent
// (kick with a few random swaps, descend, keep if better).
#include <Eigen/Core>
#include <cstdint>
#include <string>

namespace mesofrac::stochastic {

enum class CorrelationMeasure { Pearson, Spearman };

struct AnnealingOptions {
  // Defaults chosen on N = 24, K = 5...100 (benchmarks/bench_stochastic): a short annealing
  // followed by iterated descent beats a long annealing at equal time.
  int stages = 100;                    // temperature levels
  double trialsPerStagePerEntry = 10;  // trials per stage = this * N * K
  double coolingFactor = 0.9;          // T_{s+1} = c T_s
  int objectiveExponent = 2;          // even p >= 2 of sum |R - T|^p
  int restarts = 500;                  // iterated-descent rounds after the annealing (0: none)
  int kicks = 2;                       // random swaps that start each round
  CorrelationMeasure measure = CorrelationMeasure::Pearson;
  std::uint64_t seed = 1;
  Eigen::MatrixXd target;  // K x K; empty means the identity (no correlation wanted)
};

/// rms and max over the K(K-1)/2 off-diagonal pairs of |R - T|.
struct CorrelationError {
  double rms = 0;
  double max = 0;
};

struct AnnealingReport {
  CorrelationError before, after;
  double floor = 0;  // rms lower bound when K >= N, else 0
  long long trials = 0, accepted = 0;
  int stages = 0;
  double seconds = 0;
  double maxIncrementalDrift = 0;  // largest |e_incremental - e_recomputed| seen at a stage end
};

/// The sample correlation matrix of the columns of `design` (N x K).
Eigen::MatrixXd sampleCorrelation(const Eigen::MatrixXd& design, CorrelationMeasure measure);

CorrelationError correlationError(const Eigen::MatrixXd& design, const Eigen::MatrixXd& target,
                                  CorrelationMeasure measure);

/// sqrt[(K - N + 1) / ((N - 1)(K - 1))] for K >= N (the rank of R is at most N - 1), else 0.
double spuriousCorrelationFloor(int samples, int variables);

/// Reorders the entries within each column of `design` to bring its correlation close to the
/// target. Deterministic for a given seed. Throws std::invalid_argument on a bad target or a
/// constant column.
AnnealingReport annealCorrelation(Eigen::MatrixXd& design, const AnnealingOptions& options);

}  // namespace mesofrac::stochastic
