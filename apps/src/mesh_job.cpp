#include "mesh_job.hpp"

#include "mesofrac/core/stopwatch.hpp"
#include <iomanip>

#include "mesofrac/core/meso_structure.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/xdmf_writer.hpp"
#include "mesofrac/run/meso_output.hpp"
#include "output_files.hpp"

namespace mesofrac::app {

namespace {


}  // namespace

int runMeshJob(const run::MeshJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log) {
  const core::Stopwatch start;
  requireWritableDirectory(job.output.file, effective.name() + "/Output/File", mpi);
  // Every rank builds the same geometry from the seed (the mechanics will partition it).
  core::MesoStructure m = core::buildMesoStructure(job.specimen, job.placement);
  const double buildSeconds = start.seconds();
  double cellVolume = 0;
  for (double v : m.cellVolumes) cellVolume += v;
  const core::Box box = job.specimen.discreteBox();
  if (!mpi.root()) return 0;

  log << std::setprecision(6) << "mesofrac mesh: " << run::specimenKindName(job.specimen.kind) << ", discrete region " << box.extent(0)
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
    std::vector<io::XdmfPolygonSet> meso = run::writeMesoStructure(file, m);
    polygons.insert(polygons.end(), meso.begin(), meso.end());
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
