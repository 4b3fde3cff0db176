#pragma once
// Gauss-Legendre rules and composite integration on panels with prescribed break points.
#include <functional>
#include <vector>

namespace mesofrac::stochastic {

struct QuadratureRule {
  std::vector<double> nodes;    // on [-1, 1]
  std::vector<double> weights;  // sum to 2
};

/// The n-point Gauss-Legendre rule (Newton iteration on P_n; nodes exact to a few ulp).
const QuadratureRule& gaussLegendre(int n);

/// Panel boundaries covering [a, b]: the given break points inside (a, b) are kept and every
/// panel is further split so that none is wider than maxWidth.
std::vector<double> panelBoundaries(double a, double b, std::vector<double> breaks, double maxWidth);

/// Nodes and weights of a composite Gauss-Legendre rule on the panels.
void compositeRule(const std::vector<double>& boundaries, int pointsPerPanel, std::vector<double>& nodes,
                   std::vector<double>& weights);

}  // namespace mesofrac::stochastic
