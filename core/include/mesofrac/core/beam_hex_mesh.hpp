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

/// How the element length along x grows away from the band: `elementSize` at the interface, times
/// `ratio` per element outwards, at most `maximumSize` (ratio 1: uniform, as close to elementSize
/// as the support line allows). The far field is elastic and smooth: it needs no band-fine mesh.
struct HexGrading {
  double ratio = 1.0;
  double maximumSize = 0.02;  // m
};

/// Element size along x from `elementSize` (graded by `grading`); along y and z the interface grid
/// of `report`. Throws std::invalid_argument for a prism, a band as long as the beam, no interface
/// grid, or a grading ratio below 1 or a maximum size below the element size.
BeamHexMesh buildBeamHexMesh(const Specimen& specimen, const PlacementReport& report, double elementSize,
                             const HexGrading& grading = {});

}  // namespace mesofrac::core
