#pragma once
// Boundary conditions of an elastic three-point-bend test on the coupled beam: supports on the FE
// support lines x = +-S/2, y = 0 (u_y = 0 on both; u_x = 0 on the left one; u_z = 0 at the first
// node of each) and the band's surface nodes at mid-span (load line on the top, deflection gauge
// on the bottom).
#include <vector>

#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/dof_layout.hpp"
#include "mesofrac/coupling/linear_functional.hpp"

namespace mesofrac::coupling {

std::vector<PrescribedDof> threePointBendSupports(const CoupledBeamModel& model, const core::BeamHexMesh& mesh);

/// Surface nodes of the band with |x| < halfWidth on the top (top = true) or on the bottom face.
std::vector<int> midspanSurfaceNodes(const core::MesoStructure& band, double halfWidth, bool top);

/// A rigid loading plate on the top of the band: the surface nodes with |x| < halfWidth move
/// together vertically (one master DOF u_y at (0, D, b/2)). Throws std::invalid_argument when no
/// surface node lies under the plate.
RigidMaster loadingPlate(const core::MesoStructure& band, double halfWidth);

/// Opening of a gauge on the bottom face centred at x = centre with base 2 halfLength: the mean
/// u_x of the bottom nodes (surface and notch nodes at y = 0) with x in (centre, centre + h]
/// minus that of those in [centre - h, centre). Throws std::invalid_argument when a side has none.
LinearFunctional bottomOpeningGauge(const core::MesoStructure& band, double centre, double halfLength);

/// Self-weight: f_y = -density g V_n on every node (V_n its nodeVolumes share), 6 per node.
Eigen::VectorXd selfWeight(const StiffnessModel& model, double density, double gravity = 9.81);

}  // namespace mesofrac::coupling
