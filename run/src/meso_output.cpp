#include "mesofrac/run/meso_output.hpp"

#include <cstdint>

#include "mesofrac/coupling/choice_names.hpp"

namespace mesofrac::run {

namespace {

// Writes a list of faces (contacts or boundary faces) under `group`, with an XDMF-ready topology.
io::XdmfPolygonSet writeFaces(io::Hdf5File& file, const std::string& group, const std::vector<core::Facet>& faces) {
  const std::size_t m = faces.size();
  std::vector<std::int64_t> pairs, offsets{0}, topology;
  std::vector<double> area, length, distance, centroid, normal, vertices;
  for (const auto& f : faces) {
    pairs.push_back(f.first);
    pairs.push_back(f.second);
    area.push_back(f.area);
    length.push_back(f.length);
    distance.push_back(f.firstDistance);
    centroid.insert(centroid.end(), f.centroid.begin(), f.centroid.end());
    normal.insert(normal.end(), f.normal.begin(), f.normal.end());
    topology.push_back(3);  // XDMF polygon
    topology.push_back(static_cast<std::int64_t>(f.polygon.size()));
    for (const auto& v : f.polygon) {
      topology.push_back(static_cast<std::int64_t>(vertices.size() / 3));
      vertices.insert(vertices.end(), v.begin(), v.end());
    }
    offsets.push_back(static_cast<std::int64_t>(vertices.size() / 3));
  }
  file.writeInt64s(group + "/pairs", pairs.data(), {m, 2});
  file.writeDoubles(group + "/area", area);
  file.writeDoubles(group + "/length", length);
  file.writeDoubles(group + "/first_distance", distance);
  file.writeDoubles(group + "/centroid", centroid.data(), {m, 3});
  file.writeDoubles(group + "/normal", normal.data(), {m, 3});
  file.writeInt64s(group + "/polygon_offsets", offsets);
  file.writeDoubles(group + "/polygon_vertices", vertices.data(), {vertices.size() / 3, 3});
  file.writeInt64s(group + "/xdmf_topology", topology);
  io::XdmfPolygonSet set;
  set.verticesDatasetPath = group + "/polygon_vertices";
  set.vertexCount = vertices.size() / 3;
  set.topologyDatasetPath = group + "/xdmf_topology";
  set.topologyLength = topology.size();
  set.polygonCount = m;
  set.attributes = {{"area", group + "/area"}, {"length", group + "/length"}};
  return set;
}

}  // namespace

std::string specimenKindName(core::Specimen::Kind k) { return coupling::choiceName(coupling::kSpecimenTypeNames, k); }

std::vector<io::XdmfPolygonSet> writeMesoStructure(io::Hdf5File& file, const core::MesoStructure& m) {
  const core::Box box = m.specimen.discreteBox();
  std::vector<io::XdmfPolygonSet> polygons;
    const auto& s = m.specimen;
    file.writeDoubles("/specimen/discrete_box", std::vector<double>{box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]});
    file.writeAttribute("/specimen", "type", std::string(specimenKindName(s.kind)));
    file.writeDoubles("/specimen/sizes", std::vector<double>{s.depth, s.thickness, s.span, s.overhang, s.length,
                                                             s.notchDepth, s.notchWidth, s.bandWidth});
    file.writeAttribute("/specimen/sizes", "entries",
                        std::string("depth, thickness, span, overhang, length, notch depth, notch width, band width (m)"));
    const std::size_t n = m.generators.size();
    std::vector<double> positions;
    std::vector<std::int64_t> kinds;
    for (std::size_t i = 0; i < n; ++i) {
      positions.insert(positions.end(), m.generators.positions[i].begin(), m.generators.positions[i].end());
      kinds.push_back(static_cast<std::int64_t>(m.generators.kinds[i]));
    }
    file.writeDoubles("/generators/positions", positions.data(), {n, 3});
    file.writeDoubles("/generators/radii", m.generators.radii);
    file.writeInt64s("/generators/kind", kinds);
    file.writeAttribute("/generators/kind", "values", std::string("0 grain, 1 surface node, 2 interface node, 3 notch node"));
    file.writeDoubles("/generators/cell_volume", m.cellVolumes);
    polygons.push_back(writeFaces(file, "/facets", m.facets));
    polygons.back().name = "contacts";
    polygons.push_back(writeFaces(file, "/boundary_faces", m.boundaryFaces));
    polygons.back().name = "boundary faces";
    file.writeAttribute("/facets", "removed across the notch", static_cast<std::int64_t>(m.removedNotchContacts));
    file.writeAttribute("/facets", "removed interface-interface", static_cast<std::int64_t>(m.removedInterfaceContacts));
    file.writeAttribute("/generators", "grains requested", static_cast<std::int64_t>(m.placement.grainsRequested));
    file.writeAttribute("/generators", "grains placed", static_cast<std::int64_t>(m.placement.grainsPlaced));
    file.writeAttribute("/generators", "target volume fraction", m.placement.targetFraction);
    file.writeAttribute("/generators", "reached volume fraction", m.placement.reachedFraction);
    file.writeAttribute("/generators", "jammed", static_cast<std::int64_t>(m.placement.jammed));
  return polygons;
}

}  // namespace mesofrac::run
