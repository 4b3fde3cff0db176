#include "mesofrac/stochastic/separable_eole.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <queue>
#include <sstream>
#include <stdexcept>

namespace mesofrac::stochastic {

namespace {

const char* axisName(int d) { return d == 0 ? "x" : d == 1 ? "y" : "z"; }

AxisFactor decomposeAxis(const RegularGrid& grid, int d, double length) {
  AxisFactor f;
  const int n = grid.counts[static_cast<std::size_t>(d)];
  f.correlationLength = length;
  f.coordinates.resize(n);
  for (int i = 0; i < n; ++i) f.coordinates[i] = grid.coordinate(d, i);
  if (n == 1) {
    f.degenerate = true;
    f.eigenvalues = Eigen::VectorXd::Ones(1);
    f.eigenvectors = Eigen::MatrixXd::Ones(1, 1);
    return f;
  }
  // Symmetric Toeplitz matrix exp(-((x_i - x_j)/l)^2).
  Eigen::MatrixXd c(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double r = (i - j) * grid.spacing[static_cast<std::size_t>(d)] / length;
      c(i, j) = std::exp(-r * r);
    }
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c);
  // Keep the numerically positive eigenvalues, descending. Below n * eps * lambda_max they are
  // round-off; they never reach a 99 % trace but would break the ordered product enumeration.
  const Eigen::VectorXd& lambda = eig.eigenvalues();
  const double cut = n * std::numeric_limits<double>::epsilon() * lambda.maxCoeff();
  std::vector<int> kept;
  for (int i = n - 1; i >= 0; --i)
    if (lambda[i] > cut) kept.push_back(i);
  f.eigenvalues.resize(static_cast<Eigen::Index>(kept.size()));
  f.eigenvectors.resize(n, static_cast<Eigen::Index>(kept.size()));
  for (std::size_t a = 0; a < kept.size(); ++a) {
    f.eigenvalues[static_cast<Eigen::Index>(a)] = lambda[kept[a]];
    Eigen::VectorXd v = eig.eigenvectors().col(kept[a]);
    // Sign convention, so that the factors do not depend on round-off (CPU, vectorisation): the
    // first clearly non-zero component is positive. (The largest component is no rule: on a
    // uniform grid half the eigenvectors are antisymmetric, with two largest components of equal
    // size and opposite sign, and which one wins depended on the machine.)
    const double significant = 1e-3 * v.cwiseAbs().maxCoeff();
    Eigen::Index first = 0;
    while (std::abs(v[first]) <= significant) ++first;
    if (v[first] < 0) v = -v;
    f.eigenvectors.col(static_cast<Eigen::Index>(a)) = v;
  }
  return f;
}

struct Candidate {
  double eigenvalue;
  std::array<int, 3> index;
};
// Larger eigenvalue first; ties broken by the index triple, so the order is deterministic.
struct CandidateOrder {
  bool operator()(const Candidate& a, const Candidate& b) const {
    if (a.eigenvalue != b.eigenvalue) return a.eigenvalue < b.eigenvalue;
    return a.index > b.index;
  }
};

}  // namespace

void validateSeparableFieldOptions(const SeparableFieldOptions& o) {
  for (int d = 0; d < 3; ++d) {
    const auto i = static_cast<std::size_t>(d);
    std::ostringstream s;
    if (!(o.correlationLengths[i] > 0) || !std::isfinite(o.correlationLengths[i]))
      s << "correlation length along " << axisName(d) << " must be > 0, got " << o.correlationLengths[i];
    else if (o.grid.counts[i] < 1)
      s << "grid node count along " << axisName(d) << " must be >= 1, got " << o.grid.counts[i];
    else if (o.grid.counts[i] > 1 && (!(o.grid.spacing[i] > 0) || !std::isfinite(o.grid.spacing[i])))
      s << "grid spacing along " << axisName(d) << " must be > 0, got " << o.grid.spacing[i];
    if (!s.str().empty()) throw std::invalid_argument(s.str());
  }
  if (!(o.traceFraction > 0 && o.traceFraction <= 1))
    throw std::invalid_argument("trace fraction must lie in (0, 1], got " + std::to_string(o.traceFraction));
}

SeparableEoleDecomposition::SeparableEoleDecomposition(const SeparableFieldOptions& options) : options_(options) {
  validateSeparableFieldOptions(options);
  for (int d = 0; d < 3; ++d)
    axes_[static_cast<std::size_t>(d)] = decomposeAxis(options.grid, d, options.correlationLengths[static_cast<std::size_t>(d)]);

  // Enumerate product eigenvalues in decreasing order with a heap. Each triple is generated once:
  // (i+1, j, k) always, (i, j+1, k) only from i = 0, (i, j, k+1) only from i = j = 0.
  const double trace = static_cast<double>(options.grid.nodeCount());
  const double wanted = options.traceFraction * trace;
  auto value = [&](const std::array<int, 3>& t) {
    return axes_[0].eigenvalues[t[0]] * axes_[1].eigenvalues[t[1]] * axes_[2].eigenvalues[t[2]];
  };
  std::priority_queue<Candidate, std::vector<Candidate>, CandidateOrder> heap;
  heap.push({value({0, 0, 0}), {0, 0, 0}});
  double sum = 0;
  while (!heap.empty() && sum < wanted) {
    const Candidate c = heap.top();
    heap.pop();
    modes_.push_back({c.index, c.eigenvalue});
    sum += c.eigenvalue;
    const auto [i, j, k] = c.index;
    if (i + 1 < axes_[0].eigenvalues.size()) heap.push({value({i + 1, j, k}), {i + 1, j, k}});
    if (i == 0 && j + 1 < axes_[1].eigenvalues.size()) heap.push({value({i, j + 1, k}), {i, j + 1, k}});
    if (i == 0 && j == 0 && k + 1 < axes_[2].eigenvalues.size()) heap.push({value({i, j, k + 1}), {i, j, k + 1}});
  }
  // Trim the 1-D factors to the modes in use.
  const std::array<int, 3> used = usedAxisModes();
  for (int d = 0; d < 3; ++d) {
    AxisFactor& f = axes_[static_cast<std::size_t>(d)];
    f.eigenvalues.conservativeResize(used[static_cast<std::size_t>(d)]);
    f.eigenvectors.conservativeResize(Eigen::NoChange, used[static_cast<std::size_t>(d)]);
  }
}

SeparableEoleDecomposition::SeparableEoleDecomposition(const SeparableFieldOptions& options,
                                                       std::array<AxisFactor, 3> axes, std::vector<FieldMode> modes)
    : options_(options), axes_(std::move(axes)), modes_(std::move(modes)) {
  validateSeparableFieldOptions(options);
  const std::array<int, 3> used = usedAxisModes();
  for (int d = 0; d < 3; ++d)
    if (axes_[static_cast<std::size_t>(d)].eigenvectors.cols() < used[static_cast<std::size_t>(d)] ||
        axes_[static_cast<std::size_t>(d)].eigenvectors.rows() != options.grid.counts[static_cast<std::size_t>(d)])
      throw std::invalid_argument("stored field factors do not match the grid or the mode list");
}

std::array<int, 3> SeparableEoleDecomposition::usedAxisModes() const {
  std::array<int, 3> used{0, 0, 0};
  for (const auto& m : modes_)
    for (std::size_t d = 0; d < 3; ++d) used[d] = std::max(used[d], m.axisIndex[d] + 1);
  return used;
}

double SeparableEoleDecomposition::retainedTraceFraction() const {
  double sum = 0;
  for (const auto& m : modes_) sum += m.eigenvalue;
  return sum / static_cast<double>(options_.grid.nodeCount());
}

std::size_t SeparableEoleDecomposition::memoryBytes() const {
  std::size_t bytes = modes_.capacity() * sizeof(FieldMode);
  for (const auto& a : axes_)
    bytes += sizeof(double) * static_cast<std::size_t>(a.coordinates.size() + a.eigenvalues.size() + a.eigenvectors.size());
  return bytes;
}

}  // namespace mesofrac::stochastic
