#pragma once
// Separable EOLE/KL decomposition of a Gaussian random field on a regular grid (EVSB 2015
// Eqs. 4-7, Appendix A). The correlation exp(-(dx/lx)^2 - (dy/ly)^2 - (dz/lz)^2) on a tensor grid is
// C = C_x (x) C_y (x) C_z: its eigenpairs are products of the 1-D ones. The N x N matrix and the
// N x M eigenvector matrix are never formed; a mode is a triple of 1-D indices.
#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "mesofrac/stochastic/regular_grid.hpp"

namespace mesofrac::stochastic {

struct SeparableFieldOptions {
  RegularGrid grid;
  std::array<double, 3> correlationLengths{1, 1, 1};  // l_c per axis in exp(-(d/l_c)^2), m
  double traceFraction = 0.99;                       // keep the fewest modes reaching this fraction
};

/// The eigen-decomposition of one axis' correlation matrix, eigenvalues descending.
struct AxisFactor {
  Eigen::VectorXd coordinates;   // n_d node coordinates
  Eigen::VectorXd eigenvalues;   // m_d used eigenvalues (positive), descending
  Eigen::MatrixXd eigenvectors;  // n_d x m_d, unit columns, sign fixed (largest entry positive)
  double correlationLength = 1;
  bool degenerate = false;  // a single node: the field is constant along this axis
};

struct FieldMode {
  std::array<int, 3> axisIndex;  // indices into each AxisFactor
  double eigenvalue;             // product of the three 1-D eigenvalues
};

class SeparableEoleDecomposition {
 public:
  /// Decomposes; throws std::invalid_argument for non-positive lengths, spacings or counts, or a
  /// trace fraction outside (0, 1].
  explicit SeparableEoleDecomposition(const SeparableFieldOptions& options);
  /// Rebuilds from stored factors and modes (as read from a field library file).
  SeparableEoleDecomposition(const SeparableFieldOptions& options, std::array<AxisFactor, 3> axes,
                             std::vector<FieldMode> modes);

  const SeparableFieldOptions& options() const { return options_; }
  std::size_t modeCount() const { return modes_.size(); }
  const std::vector<FieldMode>& modes() const { return modes_; }
  const AxisFactor& axis(int d) const { return axes_[static_cast<std::size_t>(d)]; }
  /// Number of distinct 1-D modes used per axis (m_x, m_y, m_z).
  std::array<int, 3> usedAxisModes() const;
  /// Sum of retained eigenvalues / trace (= number of grid nodes).
  double retainedTraceFraction() const;
  /// Bytes held by the factors and the mode list.
  std::size_t memoryBytes() const;

 private:
  SeparableFieldOptions options_;
  std::array<AxisFactor, 3> axes_;
  std::vector<FieldMode> modes_;
};

/// Checks the options and throws std::invalid_argument naming the bad value.
void validateSeparableFieldOptions(const SeparableFieldOptions& options);

}  // namespace mesofrac::stochastic
