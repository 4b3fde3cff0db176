// Benchmarks of the stochastic library on this machine (numbers for doc/performance.md).
//
//   bench_stochastic [decomposition] [evaluation] [annealing] [nataf] [ot-compare]
//   mpirun --allow-run-as-root -np 2 bench_stochastic evaluation     (the 2-rank evaluation)
//
// With no section names every section runs. Times are medians of repeated runs (wall clock).
#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "mesofrac/stochastic/correlation_annealing.hpp"
#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/field_library.hpp"
#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"
#include "mesofrac/stochastic/latin_hypercube.hpp"
#include "mesofrac/stochastic/nataf.hpp"

using namespace mesofrac::stochastic;
using Clock = std::chrono::steady_clock;

namespace {
int rank = 0, ranks = 1;

double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}
double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

SeparableFieldOptions evsbGrid(int nz) {
  SeparableFieldOptions o;
  const double lc = 0.04, h = lc / 3;
  o.grid.origin = {-0.52, 0, 0};
  o.grid.spacing = {h, h, h};
  o.grid.counts = {79, 59, nz};
  o.correlationLengths = {lc, lc, lc};
  o.traceFraction = 0.99;
  return o;
}

void decomposition() {
  if (rank) return;
  std::vector<double> t;
  std::size_t modes = 0, peak = 0, kept = 0;
  std::array<int, 3> used{};
  double fraction = 0;
  for (int i = 0; i < 21; ++i) {
    const std::size_t before = mesofrac::bench::heapInUse();
    mesofrac::bench::resetHeapPeak();
    const auto start = Clock::now();
    const SeparableEoleDecomposition dec(evsbGrid(14));
    t.push_back(seconds(start));
    peak = mesofrac::bench::heapPeak() - before;
    kept = mesofrac::bench::heapInUse() - before;
    modes = dec.modeCount();
    used = dec.usedAxisModes();
    fraction = dec.retainedTraceFraction();
  }
  std::printf("decomposition 79x59x14, h = l_c/3, l_c = 40 mm, 99 %%: M = %zu (1-D modes %d/%d/%d), retained %.6f\n",
              modes, used[0], used[1], used[2], fraction);
  std::printf("  set-up time median of 21: %.2f ms; heap peak during set-up %.1f kB, kept after %.1f kB "
              "(dense correlation matrix would be %.1f GB)\n",
              1e3 * median(t), peak / 1024.0, kept / 1024.0, 65254.0 * 65254.0 * 8 / 1e9);
}

void evaluation() {
  // 200,000 random points in the grid box (facet centroids of the largest beam are about this many).
  const SeparableEoleDecomposition dec(evsbGrid(14));
  const auto& g = dec.options().grid;
  RandomEngine e(1);
  const std::size_t total = 200000;
  std::vector<std::array<double, 3>> all(total);
  for (auto& p : all)
    for (std::size_t d = 0; d < 3; ++d) p[d] = g.origin[d] + e.uniformOpen() * g.spacing[d] * (g.counts[d] - 1);
  const std::size_t block = EoleEvaluator::kBlockSize, blocks = (total + block - 1) / block;
  const std::size_t begin = std::min(total, blocks * rank / ranks * block);
  const std::size_t end = std::min(total, blocks * (rank + 1) / ranks * block);
  const std::vector<std::array<double, 3>> mine(all.begin() + static_cast<long>(begin), all.begin() + static_cast<long>(end));
  FieldLibraryOptions lo;
  lo.realizations = 24;
  lo.annealedModes = 0;
  const FieldLibrary library = FieldLibrary::generate(evsbGrid(14), lo);
  const EoleEvaluator eval(library.decomposition(), false);
  for (int r : {1, 24}) {
    const Eigen::MatrixXd xi = library.coefficients().leftCols(r);
    std::vector<double> t;
    for (int rep = 0; rep < 3; ++rep) {
      MPI_Barrier(MPI_COMM_WORLD);
      const auto start = Clock::now();
      const Eigen::MatrixXd v = eval.evaluate(mine, xi);
      double local = seconds(start), worst = 0;
      MPI_Allreduce(&local, &worst, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
      t.push_back(worst);
      if (!std::isfinite(v.sum())) std::printf("non-finite values!\n");
    }
    if (!rank)
      std::printf("evaluation at %zu points, M = %zu, %2d realization(s), %d rank(s): %.3f s (median of 3)\n", total,
                  dec.modeCount(), r, ranks, median(t));
  }
}

// Correlation control of N = 24 LHS-mean designs of K standard normals, seeds 1..seeds.
struct SeedStatistics {
  std::vector<double> before, rms, max, seconds;
  double floor = 0;
};
SeedStatistics annealOverSeeds(int k, int seeds) {
  const StandardNormalDistribution normal;
  SeedStatistics s;
  for (int seed = 1; seed <= seeds; ++seed) {
    RandomEngine engine(static_cast<std::uint64_t>(seed));
    Eigen::MatrixXd d = latinHypercubeSample({&normal}, 24, k, StratumRule::Mean, engine);
    AnnealingOptions o;
    o.seed = static_cast<std::uint64_t>(seed);
    const AnnealingReport r = annealCorrelation(d, o);
    s.before.push_back(r.before.rms);
    s.rms.push_back(r.after.rms);
    s.max.push_back(r.after.max);
    s.seconds.push_back(r.seconds);
    s.floor = r.floor;
  }
  return s;
}

void annealing() {
  if (rank) return;
  std::printf("correlation control, N = 24, LHS-mean, target I, default options, 20 seeds (median):\n");
  std::printf("  | K | rho_rms before | rho_rms after | rho_max after | floor | time [s] |\n");
  for (int k : {5, 10, 20, 30, 50, 100}) {
    const SeedStatistics st = annealOverSeeds(k, 20);
    const double floor = st.floor;
    std::printf("  | %d | %.3f | %.2e | %.2e | %s | %.3f |\n", k, median(st.before), median(st.rms), median(st.max),
                floor > 0 ? (std::to_string(floor).substr(0, 6) + " (" +
                             std::to_string(100 * (median(st.rms) / floor - 1)).substr(0, 5) + " % above)")
                                .c_str()
                          : "-",
                median(st.seconds));
  }
}

void nataf() {
  if (rank) return;
  struct Case {
    const char* name;
    GraftedGaussWeibull d;
  };
  const Case cases[] = {{"EVSB 2015 (m 24, s1 0.486, h_gr 0.364, delta_G 0.25)", GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25)},
                        {"mu_G 1, CoV_G 0.10, P_gr 1e-3", GraftedGaussWeibull::fromGaussianCore(1, 0.10, 24, 1e-3)},
                        {"mu_G 1, CoV_G 0.15, P_gr 1e-3", GraftedGaussWeibull::fromGaussianCore(1, 0.15, 24, 1e-3)},
                        {"mu_G 1, CoV_G 0.20, P_gr 1e-3", GraftedGaussWeibull::fromGaussianCore(1, 0.20, 24, 1e-3)}};
  std::printf("Nataf for grafted Gauss-Weibull pairs:\n");
  for (const auto& c : cases) {
    const auto start = Clock::now();
    const NatafPair pair(c.d, c.d);
    double worst = 0;
    for (int i = 1; i < 19; ++i) worst = std::max(worst, std::fabs(pair.marginalCorrelation(0.05 * i) - 0.05 * i));
    const double t = seconds(start) / 19;
    std::printf("  %s: mean %.5f, CoV %.4f, F(h_gr) %.3e; max |rho_X - rho_Z| over rho_Z in [0.05, 0.95] = %.2e, "
                "rho_X(0.5) = %.7f (%.1f ms per rho_X)\n",
                c.name, c.d.mean(), c.d.standardDeviation() / c.d.mean(), c.d.graftProbability(), worst,
                pair.marginalCorrelation(0.5), 1e3 * t);
  }
  const auto& gw = cases[0].d;
  const auto start = Clock::now();
  const NatafTable table(gw, 201);
  const double tableSeconds = seconds(start);
  const int n = 79;
  Eigen::MatrixXd rx(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) rx(i, j) = std::exp(-std::pow((i - j) / 3.0, 2));
  CorrelationRepairReport report;
  correctCorrelationMatrix(rx, table, &report);
  std::printf("  table of 201 nodes: %.2f s. 79-node 1-D SE matrix at h = l_c/3 corrected for the EVSB marginal: %d "
              "negative eigenvalues (smallest %.2e, mass %.2e), clipped; Frobenius change %.2e\n",
              tableSeconds, report.negativeEigenvalues, report.smallestEigenvalue, report.discardedNegativeMass,
              report.frobeniusChange);
  for (const auto& c : cases) {
    const LengthScaleFit fit = fitGaussianLengthScale(NatafTable(c.d, 101));
    std::printf("  separable length fit, %s: l_Z = %.6f l_c; max |rho_H - exp(-(d/l_c)^2)| %.2e -> %.2e\n", c.name,
                fit.scale, fit.maxErrorBefore, fit.maxErrorAfter);
  }
}

void openturnsCompare() {
  // Our side of benchmarks/openturns_compare.py, printed as key=value lines.
  if (rank) return;
  SeparableFieldOptions o = evsbGrid(1);
  std::vector<double> t;
  std::size_t modes = 0;
  double fraction = 0;
  for (int i = 0; i < 21; ++i) {
    const auto start = Clock::now();
    const SeparableEoleDecomposition dec(o);
    t.push_back(seconds(start));
    modes = dec.modeCount();
    fraction = dec.retainedTraceFraction();
  }
  std::printf("mesofrac_kl_79x59_seconds=%.6g\nmesofrac_kl_79x59_modes=%zu\nmesofrac_kl_79x59_retained=%.6f\n", median(t),
              modes, fraction);
  for (int k : {5, 10, 20}) {
    const SeedStatistics st = annealOverSeeds(k, 30);
    std::printf("mesofrac_sa_K%d_rms=%.6g\nmesofrac_sa_K%d_max=%.6g\nmesofrac_sa_K%d_seconds=%.6g\n", k, mean(st.rms), k,
                mean(st.max), k, mean(st.seconds));
  }
}
}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  std::vector<std::string> sections(argv + 1, argv + argc);
  auto wanted = [&](const char* s) {
    return sections.empty() || std::find(sections.begin(), sections.end(), s) != sections.end();
  };
  if (wanted("decomposition")) decomposition();
  if (wanted("evaluation")) evaluation();
  if (wanted("annealing")) annealing();
  if (wanted("nataf")) nataf();
  if (!sections.empty() && wanted("ot-compare")) openturnsCompare();
  MPI_Finalize();
  return 0;
}
