#include "mesh_job.hpp"

#include <chrono>
#include <iomanip>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"
#include "output_files.hpp"

namespace mesofrac::app {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

const char* kindName(core::Specimen::Kind k) { return k == core::Specimen::Kind::Prism ? "Prism" : "Three-Point Bend Beam"; }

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

int runMeshJob(const MeshJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log) {
  const auto start = Clock::now();
  requireWritableDirectory(job.output.file, effective.name() + "/Output/File", mpi);
  // Every rank builds the same geometry from the seed (the mechanics will partition it).
  core::MesoStructure m = core::buildMesoStructure(job.specimen, job.placement);
  const double buildSeconds = secondsSince(start);
  double cellVolume = 0;
  for (double v : m.cellVolumes) cellVolume += v;
  const core::Box box = job.specimen.discreteBox();
  if (!mpi.root()) return 0;

  log << std::setprecision(6) << "mesofrac mesh: " << kindName(job.specimen.kind) << ", discrete region " << box.extent(0)
      << " x " << box.extent(1) << " x " << box.extent(2) << " m\n"
      << "mesofrac mesh: " << m.placement.summary() << "\n"
      << "mesofrac mesh: " << m.generators.count(core::GeneratorKind::Grain) << " grains, "
      << m.generators.count(core::GeneratorKind::SurfaceNode) << " surface nodes, "
      << m.generators.count(core::GeneratorKind::InterfaceNode) << " interface nodes, "
      << m.generators.count(core::GeneratorKind::NotchNode) << " notch nodes; " << m.facets.size() << " contacts ("
      << m.removedNotchContacts << " removed across the notch, " << m.removedInterfaceContacts
      << " interface-interface removed); cell volumes sum to " << std::setprecision(12) << cellVolume / box.volume()
      << " of the region; " << std::setprecision(3) << buildSeconds << " s\n";

  const std::string xdmfName = fileStem(job.output.file) + ".xdmf";
  io::AtomicOutput output({job.output.file, xdmfName});
  std::vector<io::XdmfPolygonSet> polygons;
  {
    io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
    file.writeString("/input/parameters", input::toYaml(effective));
    file.writeAttribute("/input", "format", std::string("mesofrac mesh result 1"));
    const auto& s = job.specimen;
    file.writeDoubles("/specimen/discrete_box", std::vector<double>{box.lo[0], box.lo[1], box.lo[2], box.hi[0], box.hi[1], box.hi[2]});
    file.writeAttribute("/specimen", "type", std::string(kindName(s.kind)));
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
    file.writeDoubles("/timers/seconds", std::vector<double>{buildSeconds});
    file.writeAttribute("/timers/seconds", "entries", std::string("placement and tessellation"));
    file.close();
  }
  io::XdmfPointCloud cloud{"generators", "/generators/positions", m.generators.size(),
                           {{"radius", "/generators/radii"}, {"kind", "/generators/kind", true},
                            {"cell_volume", "/generators/cell_volume"}}};
  io::writeXdmf(output.temporaryName(1), job.output.file, {}, {cloud}, polygons);
  output.commit();
  log << "mesofrac mesh: wrote " << job.output.file << " and " << xdmfName << "\n";
  if (job.output.plot) deferPlot(job.output.file, fileStem(job.output.file) + "_slice.png", job.output.plotSliceZ, log);
  return 0;
}

}  // namespace mesofrac::app
