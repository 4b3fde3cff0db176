#pragma once
// The structured 8-node hexahedral mesh of a three-point-bend beam outside the discrete band:
// two blocks |x| in [w/2, L/2]. On each interface plane x = +-w/2 its nodes are every s-th point
// (s = the report's interface subdivision) of the band's interface grid (the auxiliary particles),
// and the support lines x = +-S/2, y = 0 are node lines.
#include <array>
#include <vector>

#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/core/specimen.hpp"

namespace mesofrac::core {

struct BeamHexMesh {
  std::vector<Vec3> nodes;
  std::vector<std::array<int, 8>> elements;  // Hex8Element node order
  /// interfaceNodes[side][j + (ny+1) k]: the node at grid point (j, k) of the plane x = -w/2 (side 0)
  /// or x = +w/2 (side 1): the interface particle at fine grid point (s j, s k) of placeGenerators.
  std::array<std::vector<int>, 2> interfaceNodes;
  std::array<std::vector<int>, 2> supportNodes;  // the nodes on x = -S/2 and x = +S/2 at y = 0
};

/// Element size along x close to `elementSize`; along y and z the interface grid of `report`.
/// Throws std::invalid_argument for a prism, a band as long as the beam, or no interface grid.
BeamHexMesh buildBeamHexMesh(const Specimen& specimen, const PlacementReport& report, double elementSize);

}  // namespace mesofrac::core
