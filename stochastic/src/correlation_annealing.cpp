#include "mesofrac/stochastic/correlation_annealing.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "mesofrac/stochastic/random_engine.hpp"

namespace mesofrac::stochastic {

namespace {

// Column scores whose plain inner product / N is the correlation: standardised values (Pearson)
// or standardised average ranks (Spearman).
Eigen::MatrixXd standardizedScores(const Eigen::MatrixXd& design, CorrelationMeasure measure) {
  const Eigen::Index n = design.rows();
  Eigen::MatrixXd scores(design.rows(), design.cols());
  for (Eigen::Index k = 0; k < design.cols(); ++k) {
    Eigen::VectorXd col = design.col(k);
    if (measure == CorrelationMeasure::Spearman) {
      std::vector<Eigen::Index> order(static_cast<std::size_t>(n));
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return col[a] < col[b]; });
      Eigen::VectorXd ranks(n);
      for (Eigen::Index i = 0; i < n;) {
        Eigen::Index j = i;
        while (j + 1 < n && col[order[static_cast<std::size_t>(j + 1)]] == col[order[static_cast<std::size_t>(i)]]) ++j;
        for (Eigen::Index t = i; t <= j; ++t) ranks[order[static_cast<std::size_t>(t)]] = 0.5 * (i + j);
        i = j + 1;
      }
      col = ranks;
    }
    const double mean = col.mean();
    col.array() -= mean;
    const double norm = std::sqrt(col.squaredNorm() / static_cast<double>(n));
    if (!(norm > 0)) {
      std::ostringstream s;
      s << "correlation control: variable " << k << " is constant over the samples";
      throw std::invalid_argument(s.str());
    }
    scores.col(k) = col / norm;
  }
  return scores;
}

Eigen::MatrixXd checkedTarget(const Eigen::MatrixXd& target, Eigen::Index k) {
  if (target.size() == 0) return Eigen::MatrixXd::Identity(k, k);
  if (target.rows() != k || target.cols() != k)
    throw std::invalid_argument("correlation control: the target matrix must be " + std::to_string(k) + " x " +
                                std::to_string(k));
  for (Eigen::Index i = 0; i < k; ++i)
    for (Eigen::Index j = 0; j < k; ++j) {
      const bool ok = i == j ? target(i, j) == 1.0 : (std::fabs(target(i, j)) <= 1 && target(i, j) == target(j, i));
      if (!ok)
        throw std::invalid_argument("correlation control: the target must be symmetric with unit diagonal and "
                                    "entries in [-1, 1]; entry (" + std::to_string(i) + ", " + std::to_string(j) +
                                    ") is " + std::to_string(target(i, j)));
    }
  return target;
}

double power(double x, int p) {
  const double x2 = x * x;
  double r = x2;
  for (int e = 2; e < p; e += 2) r *= x2;
  return r;
}

}  // namespace

Eigen::MatrixXd sampleCorrelation(const Eigen::MatrixXd& design, CorrelationMeasure measure) {
  const Eigen::MatrixXd s = standardizedScores(design, measure);
  Eigen::MatrixXd r = s.transpose() * s / static_cast<double>(design.rows());
  r.diagonal().setOnes();
  return r;
}

CorrelationError correlationError(const Eigen::MatrixXd& design, const Eigen::MatrixXd& target,
                                  CorrelationMeasure measure) {
  const Eigen::Index k = design.cols();
  const Eigen::MatrixXd t = checkedTarget(target, k);
  const Eigen::MatrixXd r = sampleCorrelation(design, measure);
  CorrelationError e;
  double sum = 0;
  for (Eigen::Index j = 1; j < k; ++j)
    for (Eigen::Index i = 0; i < j; ++i) {
      const double d = std::fabs(r(i, j) - t(i, j));
      sum += d * d;
      e.max = std::max(e.max, d);
    }
  const double pairs = 0.5 * static_cast<double>(k) * static_cast<double>(k - 1);
  e.rms = pairs > 0 ? std::sqrt(sum / pairs) : 0;
  return e;
}

double spuriousCorrelationFloor(int n, int k) {
  if (k < n || k < 2 || n < 2) return 0;
  return std::sqrt(static_cast<double>(k - n + 1) / ((n - 1.0) * (k - 1.0)));
}

namespace {

// The working state of the reordering: row-major standardised scores (rows a and b contiguous),
// the original row of every entry, and the error matrix e = R - T kept up to date incrementally.
class SwapState {
 public:
  SwapState(const Eigen::MatrixXd& scores, const Eigen::MatrixXd& target, int exponent)
      : n_(static_cast<int>(scores.rows())), k_(static_cast<int>(scores.cols())), p_(exponent), target_(target),
        w_(static_cast<std::size_t>(n_) * k_), origin_(w_.size()), e_(static_cast<std::size_t>(k_) * k_),
        delta_(static_cast<std::size_t>(k_)) {
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < k_; ++j) {
        w_[idx(i, j)] = scores(i, j);
        origin_[idx(i, j)] = i;
      }
    recompute(false);
  }

  int samples() const { return n_; }
  int variables() const { return k_; }
  double objective() const { return objective_; }
  double drift() const { return drift_; }
  const std::vector<int>& origin() const { return origin_; }
  void setOrigin(const std::vector<int>& origin, const Eigen::MatrixXd& scores) {
    origin_ = origin;
    for (int i = 0; i < n_; ++i)
      for (int j = 0; j < k_; ++j) w_[idx(i, j)] = scores(origin_[idx(i, j)], j);
    recompute(false);
  }

  /// Change of the objective if samples a and b of variable v were swapped; fills delta_.
  double swapChange(int v, int a, int b) {
    const double* wa = &w_[idx(a, 0)];
    const double* wb = &w_[idx(b, 0)];
    const double* ev = &e_[static_cast<std::size_t>(v) * k_];
    const double d = (wb[v] - wa[v]) / n_;
    double change = 0;
    for (int j = 0; j < k_; ++j) {
      const double dj = d * (wa[j] - wb[j]);
      delta_[static_cast<std::size_t>(j)] = dj;
      change += termChange(ev[j], dj);
    }
    return change - termChange(ev[v], delta_[static_cast<std::size_t>(v)]);  // the diagonal does not count
  }

  /// Applies the swap whose change swapChange() computed last.
  void applySwap(int v, int a, int b, double change) {
    for (int j = 0; j < k_; ++j) {
      if (j == v) continue;
      e_[static_cast<std::size_t>(v) * k_ + j] += delta_[static_cast<std::size_t>(j)];
      e_[static_cast<std::size_t>(j) * k_ + v] = e_[static_cast<std::size_t>(v) * k_ + j];
    }
    std::swap(w_[idx(a, v)], w_[idx(b, v)]);
    std::swap(origin_[idx(a, v)], origin_[idx(b, v)]);
    objective_ += change;
  }

  /// Recomputes e and the objective from the scores (removes the round-off drift of the
  /// incremental updates and, with measureDrift, records its size).
  void recompute(bool measureDrift = true) {
    objective_ = 0;
    for (int a = 0; a < k_; ++a)
      for (int b = 0; b < k_; ++b) {
        double r = 0;
        for (int i = 0; i < n_; ++i) r += w_[idx(i, a)] * w_[idx(i, b)];
        const double err = a == b ? 0.0 : r / n_ - target_(a, b);
        double& stored = e_[static_cast<std::size_t>(a) * k_ + b];
        if (measureDrift) drift_ = std::max(drift_, std::fabs(stored - err));
        stored = err;
        if (a < b) objective_ += power(err, p_);
      }
  }

 private:
  std::size_t idx(int row, int col) const { return static_cast<std::size_t>(row) * k_ + col; }
  double termChange(double e, double d) const { return p_ == 2 ? d * (2 * e + d) : power(e + d, p_) - power(e, p_); }

  int n_, k_, p_;
  Eigen::MatrixXd target_;
  std::vector<double> w_;
  std::vector<int> origin_;
  std::vector<double> e_, delta_;
  double objective_ = 0, drift_ = 0;
};

// Steepest descent in the swap neighbourhood: applies the best improving swap of each variable
// in turn until none improves. Returns the number of swaps made.
long long descend(SwapState& s) {
  long long made = 0;
  bool improved = true;
  while (improved) {
    improved = false;
    for (int v = 0; v < s.variables(); ++v) {
      double best = -1e-15 * std::max(1.0, s.objective());
      int bestA = -1, bestB = -1;
      for (int a = 0; a < s.samples(); ++a)
        for (int b = a + 1; b < s.samples(); ++b) {
          const double change = s.swapChange(v, a, b);
          if (change < best) {
            best = change;
            bestA = a;
            bestB = b;
          }
        }
      if (bestA >= 0) {
        s.applySwap(v, bestA, bestB, s.swapChange(v, bestA, bestB));
        improved = true;
        ++made;
      }
    }
  }
  return made;
}

}  // namespace

AnnealingReport annealCorrelation(Eigen::MatrixXd& design, const AnnealingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const int n = static_cast<int>(design.rows()), k = static_cast<int>(design.cols());
  if (n < 2 || k < 2) throw std::invalid_argument("correlation control needs at least 2 samples and 2 variables");
  if (options.objectiveExponent < 2 || options.objectiveExponent % 2 != 0)
    throw std::invalid_argument("correlation control: the objective exponent must be an even number >= 2");
  if (!(options.coolingFactor > 0 && options.coolingFactor < 1) || options.stages < 1 ||
      !(options.trialsPerStagePerEntry > 0) || options.restarts < 0 || options.kicks < 1)
    throw std::invalid_argument(
        "correlation control: stages >= 1, trials > 0, cooling in (0, 1), restarts >= 0 and kicks >= 1 are required");
  const Eigen::MatrixXd target = checkedTarget(options.target, k);

  AnnealingReport report;
  report.before = correlationError(design, target, options.measure);
  report.floor = spuriousCorrelationFloor(n, k);

  const Eigen::MatrixXd scores = standardizedScores(design, options.measure);
  SwapState state(scores, target, options.objectiveExponent);
  RandomEngine engine(options.seed);
  auto randomMove = [&](int& v, int& a, int& b) {
    v = static_cast<int>(engine.uniformIndex(static_cast<std::uint64_t>(k)));
    a = static_cast<int>(engine.uniformIndex(static_cast<std::uint64_t>(n)));
    b = static_cast<int>(engine.uniformIndex(static_cast<std::uint64_t>(n - 1)));
    if (b >= a) ++b;
  };

  // Phase 1, annealing. Initial temperature: the mean size of the objective change of random moves.
  double temperature = 0;
  const int probes = std::max(100, n * k);
  for (int t = 0; t < probes; ++t) {
    int v, a, b;
    randomMove(v, a, b);
    temperature += std::fabs(state.swapChange(v, a, b));
  }
  temperature /= probes;
  const long long trialsPerStage =
      std::max<long long>(1, static_cast<long long>(options.trialsPerStagePerEntry * n * k));
  double bestObjective = state.objective();
  std::vector<int> bestOrigin = state.origin();
  for (int stage = 0; stage < options.stages && temperature > 0; ++stage) {
    for (long long t = 0; t < trialsPerStage; ++t) {
      int v, a, b;
      randomMove(v, a, b);
      const double change = state.swapChange(v, a, b);
      ++report.trials;
      if (change <= 0 || engine.uniformOpen() < std::exp(-change / temperature)) {
        state.applySwap(v, a, b, change);
        ++report.accepted;
      }
    }
    state.recompute();
    if (state.objective() < bestObjective) {
      bestObjective = state.objective();
      bestOrigin = state.origin();
    }
    temperature *= options.coolingFactor;
    report.stages = stage + 1;
  }

  // Phase 2, iterated descent from the best annealed state: a few random swaps, steepest descent
  // to the nearest optimum of the swap neighbourhood, kept when better. This leaves the plateau
  // where single-swap annealing stops.
  state.setOrigin(bestOrigin, scores);
  report.accepted += descend(state);
  bestObjective = state.objective();
  bestOrigin = state.origin();
  // For K >= N the annealing already reaches the rank floor (measured: within 1e-4 of it), and a
  // round costs O(K^2 N^2): no rounds there.
  const int rounds = k >= n ? 0 : options.restarts;
  for (int r = 0; r < rounds; ++r) {
    for (int kick = 0; kick < options.kicks; ++kick) {
      int v, a, b;
      randomMove(v, a, b);
      state.applySwap(v, a, b, state.swapChange(v, a, b));
    }
    report.accepted += options.kicks + descend(state);
    state.recompute();
    if (state.objective() < bestObjective) {
      bestObjective = state.objective();
      bestOrigin = state.origin();
    } else {
      state.setOrigin(bestOrigin, scores);
    }
  }
  report.maxIncrementalDrift = state.drift();

  const Eigen::MatrixXd original = design;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < k; ++j) design(i, j) = original(bestOrigin[static_cast<std::size_t>(i) * k + j], j);
  report.after = correlationError(design, target, options.measure);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace mesofrac::stochastic
