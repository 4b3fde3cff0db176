#include "mesofrac/core/meso_structure.hpp"

#include <stdexcept>

namespace mesofrac::core {

bool crossesNotch(const Vec3& a, const Vec3& b, double notchDepth) {
  if ((a[0] < 0) == (b[0] < 0) || a[0] == b[0]) return false;
  const double t = -a[0] / (b[0] - a[0]);
  const double y = a[1] + t * (b[1] - a[1]);
  return y < notchDepth;
}

MesoStructure tessellate(const Specimen& specimen, GeneratorSet generators) {
  MesoStructure m;
  m.specimen = specimen;
  m.generators = std::move(generators);
  const Box box = specimen.discreteBox();
  geometry::PowerTessellation t =
      geometry::computeMirroredPowerTessellation(m.generators.positions, m.generators.radii, box.lo, box.hi);
  if (!t.hiddenGenerators.empty())
    throw std::runtime_error("power tessellation: " + std::to_string(t.hiddenGenerators.size()) +
                             " generator(s) have an empty cell (first: " + std::to_string(t.hiddenGenerators[0]) +
                             "); a node lies inside a grain's power range: increase the node clearance");
  m.cellVolumes = std::move(t.cellVolumes);
  m.boundaryFaces = std::move(t.boundaryFaces);
  const auto& kinds = m.generators.kinds;
  for (auto& f : t.facets) {
    const auto a = static_cast<std::size_t>(f.first), b = static_cast<std::size_t>(f.second);
    if (kinds[a] == GeneratorKind::InterfaceNode && kinds[b] == GeneratorKind::InterfaceNode) {
      ++m.removedInterfaceContacts;
      continue;
    }
    if (specimen.hasNotch() && crossesNotch(m.generators.positions[a], m.generators.positions[b], specimen.notchDepth)) {
      ++m.removedNotchContacts;
      continue;
    }
    m.facets.push_back(std::move(f));
  }
  return m;
}

MesoStructure buildMesoStructure(const Specimen& specimen, const PlacementOptions& options) {
  PlacementReport report;
  GeneratorSet generators = placeGenerators(specimen, options, &report);
  MesoStructure m = tessellate(specimen, std::move(generators));
  m.placement = report;
  return m;
}

}  // namespace mesofrac::core
