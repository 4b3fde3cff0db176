#pragma once
// The power (Laguerre) tessellation of weighted generators (weight r^2) in a box, with every
// generator mirrored across the six faces so that the cells meet the box surface exactly
// (doc/model.md 1.2-1.3). Plain-data API: no CGAL type appears here, and the one translation unit that
// includes CGAL includes no Trilinos header.
#include <array>
#include <vector>

namespace mesofrac::geometry {

using Point = std::array<double, 3>;

struct PowerFacet {
  int first = 0, second = 0;  // generator indices, first < second
  double area = 0;
  Point centroid{};           // area centroid of the face polygon
  Point normal{};             // (x_second - x_first) / length: the face is exactly perpendicular to it
  double length = 0;          // |x_second - x_first|
  double firstDistance = 0;   // signed distance of the face plane from x_first along the normal
  std::vector<Point> polygon; // face vertices in order
};

struct PowerTessellation {
  std::vector<PowerFacet> facets;        // between two generators of the box (contacts)
  std::vector<PowerFacet> boundaryFaces; // a generator's face on the box surface (second = -1 - face)
  std::vector<double> cellVolumes;       // per generator
  std::vector<int> hiddenGenerators;     // generators with an empty power cell
};

/// Computes the mirrored power tessellation. Faces with area <= areaTolerance * length^2 are
/// dropped (degenerate faces from the symmetric mirror configuration).
PowerTessellation computeMirroredPowerTessellation(const std::vector<Point>& positions, const std::vector<double>& radii,
                                                   const Point& boxLo, const Point& boxHi, double areaTolerance = 1e-12);

}  // namespace mesofrac::geometry
