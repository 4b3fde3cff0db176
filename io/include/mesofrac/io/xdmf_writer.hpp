#pragma once
// XDMF 3 side files that point into an HDF5 file, so ParaView opens mesofrac results.
#include <cstddef>
#include <string>
#include <vector>

namespace mesofrac::io {

/// One node-centred scalar field stored in the HDF5 file.
struct XdmfAttribute {
  std::string name;
  std::string datasetPath;  // e.g. "/evaluation/gaussian/realization_0"
  bool integer = false;     // an int64 dataset instead of float64
};

/// A regular grid (origin, spacing, node counts along x, y, z) with node data.
struct XdmfRegularGrid {
  std::string name;
  double origin[3] = {0, 0, 0};
  double spacing[3] = {1, 1, 1};
  std::size_t counts[3] = {1, 1, 1};
  std::vector<XdmfAttribute> attributes;  // datasets of shape counts[0]*counts[1]*counts[2], x fastest
};

/// A cloud of points (dataset of shape n x 3) with point data.
struct XdmfPointCloud {
  std::string name;
  std::string pointsDatasetPath;
  std::size_t pointCount = 0;
  std::vector<XdmfAttribute> attributes;
};

/// Planar polygons (facets): vertices (V x 3) and a Mixed topology dataset of int64 with
/// [3, n, i_0 ... i_(n-1)] per polygon; attributes hold one value per polygon.
struct XdmfPolygonSet {
  std::string name;
  std::string verticesDatasetPath;
  std::size_t vertexCount = 0;
  std::string topologyDatasetPath;
  std::size_t topologyLength = 0;
  std::size_t polygonCount = 0;
  std::vector<XdmfAttribute> attributes;
};

/// Writes the XDMF file `xdmfName` referring to `h5FileName` (stored relative, by base name).
void writeXdmf(const std::string& xdmfName, const std::string& h5FileName,
               const std::vector<XdmfRegularGrid>& grids, const std::vector<XdmfPointCloud>& clouds,
               const std::vector<XdmfPolygonSet>& polygons = {});

}  // namespace mesofrac::io
