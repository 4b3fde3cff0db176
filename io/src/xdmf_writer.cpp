#include "mesofrac/io/xdmf_writer.hpp"

#include "mesofrac/io/atomic_output.hpp"

#include <fstream>
#include <iomanip>
#include <stdexcept>

namespace mesofrac::io {
namespace {

std::string baseName(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

void writeAttributes(std::ostream& out, const std::string& h5, const std::vector<XdmfAttribute>& attributes,
                     const std::string& dims, const char* center = "Node") {
  for (const auto& a : attributes) {
    out << "      <Attribute Name=\"" << a.name << "\" AttributeType=\"Scalar\" Center=\"" << center << "\">\n"
        << "        <DataItem Dimensions=\"" << dims << "\" NumberType=\"" << (a.integer ? "Int" : "Float")
        << "\" Precision=\"8\" Format=\"HDF\">"
        << h5 << ":" << a.datasetPath << "</DataItem>\n"
        << "      </Attribute>\n";
  }
}

}  // namespace

void writeXdmf(const std::string& xdmfName, const std::string& h5FileName, const std::vector<XdmfRegularGrid>& grids,
               const std::vector<XdmfPointCloud>& clouds, const std::vector<XdmfPolygonSet>& polygons) {
  std::ofstream out(xdmfName);
  if (!out) throw std::runtime_error("cannot write XDMF file '" + finalNameOf(xdmfName) + "'");
  const std::string h5 = baseName(h5FileName);
  out << std::setprecision(17);
  out << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n  <Domain>\n";
  for (const auto& g : grids) {
    // XDMF orders the axes slowest first (z y x); datasets are stored with x fastest.
    const std::string dims =
        std::to_string(g.counts[2]) + " " + std::to_string(g.counts[1]) + " " + std::to_string(g.counts[0]);
    out << "    <Grid Name=\"" << g.name << "\" GridType=\"Uniform\">\n"
        << "      <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << dims << "\"/>\n"
        << "      <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
        << "        <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << g.origin[2]
        << " " << g.origin[1] << " " << g.origin[0] << "</DataItem>\n"
        << "        <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << g.spacing[2]
        << " " << g.spacing[1] << " " << g.spacing[0] << "</DataItem>\n"
        << "      </Geometry>\n";
    writeAttributes(out, h5, g.attributes, dims);
    out << "    </Grid>\n";
  }
  for (const auto& c : clouds) {
    const std::string n = std::to_string(c.pointCount);
    out << "    <Grid Name=\"" << c.name << "\" GridType=\"Uniform\">\n"
        << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n << "\" NodesPerElement=\"1\"/>\n"
        << "      <Geometry GeometryType=\"XYZ\">\n"
        << "        <DataItem Dimensions=\"" << n << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
        << ":" << c.pointsDatasetPath << "</DataItem>\n"
        << "      </Geometry>\n";
    writeAttributes(out, h5, c.attributes, n);
    out << "    </Grid>\n";
  }
  for (const auto& p : polygons) {
    out << "    <Grid Name=\"" << p.name << "\" GridType=\"Uniform\">\n"
        << "      <Topology TopologyType=\"Mixed\" NumberOfElements=\"" << p.polygonCount << "\">\n"
        << "        <DataItem Dimensions=\"" << p.topologyLength << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">"
        << h5 << ":" << p.topologyDatasetPath << "</DataItem>\n"
        << "      </Topology>\n"
        << "      <Geometry GeometryType=\"XYZ\">\n"
        << "        <DataItem Dimensions=\"" << p.vertexCount << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">"
        << h5 << ":" << p.verticesDatasetPath << "</DataItem>\n"
        << "      </Geometry>\n";
    writeAttributes(out, h5, p.attributes, std::to_string(p.polygonCount), "Cell");
    out << "    </Grid>\n";
  }
  out << "  </Domain>\n</Xdmf>\n";
  closeChecked(out, xdmfName);
}

}  // namespace mesofrac::io
