#pragma once
// A linear functional of the displacements (a CMOD, a gauge opening, a plate displacement):
// the sum of coefficient x q[index] over system-vector indices.
#include <Eigen/Core>
#include <utility>
#include <vector>

namespace mesofrac::coupling {

struct LinearFunctional {
  std::vector<std::pair<Eigen::Index, double>> terms;
  double operator()(const Eigen::VectorXd& q) const {
    double v = 0;
    for (const auto& [i, c] : terms) v += c * q[i];
    return v;
  }
};

}  // namespace mesofrac::coupling
