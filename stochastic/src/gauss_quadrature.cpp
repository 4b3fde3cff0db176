#include "mesofrac/stochastic/gauss_quadrature.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

namespace mesofrac::stochastic {

namespace {
QuadratureRule computeGaussLegendre(int n) {
  QuadratureRule rule;
  rule.nodes.resize(static_cast<std::size_t>(n));
  rule.weights.resize(static_cast<std::size_t>(n));
  const double pi = std::acos(-1.0);
  for (int i = 0; i < (n + 1) / 2; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n + 0.5));
    double dp = 0;
    for (int iter = 0; iter < 100; ++iter) {
      double p0 = 1, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      if (n == 1) {
        p1 = x;
        p0 = 1;
      }
      dp = n * (x * p1 - p0) / (x * x - 1);
      const double dx = p1 / dp;
      x -= dx;
      if (std::fabs(dx) < 1e-16) break;
    }
    // Recompute the derivative at the converged node for the weight.
    double p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const double p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    dp = n == 1 ? 1.0 : n * (x * p1 - p0) / (x * x - 1);
    const double w = 2.0 / ((1 - x * x) * dp * dp);
    rule.nodes[static_cast<std::size_t>(i)] = -x;
    rule.nodes[static_cast<std::size_t>(n - 1 - i)] = x;
    rule.weights[static_cast<std::size_t>(i)] = w;
    rule.weights[static_cast<std::size_t>(n - 1 - i)] = w;
  }
  if (n == 1) {
    rule.nodes[0] = 0;
    rule.weights[0] = 2;
  }
  return rule;
}
}  // namespace

const QuadratureRule& gaussLegendre(int n) {
  if (n < 1) throw std::invalid_argument("gaussLegendre: the number of points must be >= 1");
  static std::mutex mutex;
  static std::map<int, QuadratureRule> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, computeGaussLegendre(n)).first;
  return it->second;
}

std::vector<double> panelBoundaries(double a, double b, std::vector<double> breaks, double maxWidth) {
  std::vector<double> points{a};
  std::sort(breaks.begin(), breaks.end());
  for (double x : breaks)
    if (x > a && x < b) points.push_back(x);
  points.push_back(b);
  std::vector<double> out{a};
  for (std::size_t i = 1; i < points.size(); ++i) {
    const double lo = points[i - 1], hi = points[i];
    const int pieces = std::max(1, static_cast<int>(std::ceil((hi - lo) / maxWidth)));
    for (int k = 1; k < pieces; ++k) out.push_back(lo + (hi - lo) * k / pieces);
    out.push_back(hi);
  }
  return out;
}

void compositeRule(const std::vector<double>& boundaries, int pointsPerPanel, std::vector<double>& nodes,
                   std::vector<double>& weights) {
  const QuadratureRule& rule = gaussLegendre(pointsPerPanel);
  nodes.clear();
  weights.clear();
  for (std::size_t p = 1; p < boundaries.size(); ++p) {
    const double half = 0.5 * (boundaries[p] - boundaries[p - 1]);
    const double mid = 0.5 * (boundaries[p] + boundaries[p - 1]);
    for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
      nodes.push_back(mid + half * rule.nodes[i]);
      weights.push_back(half * rule.weights[i]);
    }
  }
}

}  // namespace mesofrac::stochastic
