#include "mesofrac/coupling/beam_loading.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mesofrac::coupling {

std::vector<PrescribedDof> threePointBendSupports(const CoupledBeamModel& model, const core::BeamHexMesh& mesh) {
  std::vector<PrescribedDof> supports;
  for (int side = 0; side < 2; ++side) {
    const auto& line = mesh.supportNodes[static_cast<std::size_t>(side)];
    for (int n : line) {
      const int m = model.modelNodeOfMeshNode(n);
      supports.push_back({m, 1, 0.0});
      if (side == 0) supports.push_back({m, 0, 0.0});
    }
    if (!line.empty()) supports.push_back({model.modelNodeOfMeshNode(line.front()), 2, 0.0});
  }
  return supports;
}

std::vector<int> midspanSurfaceNodes(const core::MesoStructure& band, double halfWidth, bool top) {
  const core::Box box = band.specimen.discreteBox();
  const double tol = 1e-5 * box.extent(1);
  std::vector<int> nodes;
  for (std::size_t i = 0; i < band.generators.size(); ++i) {
    const auto& p = band.generators.positions[i];
    if (band.generators.kinds[i] == core::GeneratorKind::SurfaceNode && std::fabs(p[0]) < halfWidth &&
        (top ? p[1] > box.hi[1] - tol : p[1] < box.lo[1] + tol))
      nodes.push_back(static_cast<int>(i));
  }
  return nodes;
}

RigidMaster loadingPlate(const core::MesoStructure& band, double halfWidth) {
  const core::Box box = band.specimen.discreteBox();
  RigidMaster plate;
  plate.slaves = midspanSurfaceNodes(band, halfWidth, true);
  if (plate.slaves.empty()) throw std::invalid_argument("loading plate: no surface node lies under the plate (widen it)");
  plate.dof = 1;
  plate.position = Eigen::Vector3d(0, box.hi[1], 0.5 * (box.lo[2] + box.hi[2]));
  return plate;
}

LinearFunctional bottomOpeningGauge(const core::MesoStructure& band, double centre, double halfLength) {
  const core::Box box = band.specimen.discreteBox();
  const double tol = 1e-5 * box.extent(1);
  std::vector<int> sides[2];
  for (std::size_t i = 0; i < band.generators.size(); ++i) {
    const auto& p = band.generators.positions[i];
    if (band.generators.kinds[i] == core::GeneratorKind::Grain || band.generators.kinds[i] == core::GeneratorKind::InterfaceNode) continue;
    if (p[1] > box.lo[1] + tol) continue;
    const double dx = p[0] - centre;
    if (dx > 0 && dx <= halfLength) sides[1].push_back(static_cast<int>(i));
    if (dx < 0 && dx >= -halfLength) sides[0].push_back(static_cast<int>(i));
  }
  if (sides[0].empty() || sides[1].empty())
    throw std::invalid_argument("opening gauge at x = " + std::to_string(centre) + " m: no bottom node within " +
                                std::to_string(halfLength) + " m on one side (lengthen the gauge)");
  LinearFunctional f;
  for (int side = 0; side < 2; ++side)
    for (int n : sides[side]) f.terms.emplace_back(6 * static_cast<Eigen::Index>(n), (side ? 1.0 : -1.0) / static_cast<double>(sides[side].size()));
  return f;
}

Eigen::VectorXd selfWeight(const StiffnessModel& model, double density, double gravity) {
  const std::vector<double> volumes = model.nodeVolumes();
  Eigen::VectorXd f = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(6 * model.nodeCount()));
  for (std::size_t n = 0; n < volumes.size(); ++n) f[static_cast<Eigen::Index>(6 * n + 1)] = -density * gravity * volumes[n];
  return f;
}

}  // namespace mesofrac::coupling
