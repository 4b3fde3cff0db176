#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/core/hex8_element.hpp"

using namespace mesofrac::core;

namespace {
// The volume of the mesh's elements (each throws on a non-positive Jacobian).
double meshVolume(const BeamHexMesh& mesh) {
  double volume = 0;
  for (const auto& e : mesh.elements) {
    std::array<Eigen::Vector3d, 8> x;
    for (int a = 0; a < 8; ++a) {
      const auto& p = mesh.nodes[static_cast<std::size_t>(e[static_cast<std::size_t>(a)])];
      x[static_cast<std::size_t>(a)] = Eigen::Vector3d(p[0], p[1], p[2]);
    }
    volume += Hex8Element(x).volume();
  }
  return volume;
}

Specimen beam() {
  Specimen s;
  s.depth = 0.04;
  s.thickness = 0.04;
  s.span = 0.08704;
  s.overhang = 0.00448;
  s.notchDepth = 0.012;
  s.bandWidth = 0.04;
  return s;
}
}  // namespace

TEST(BeamHexMesh, InterfaceNodesCoincideWithTheAuxiliaryParticles) {
  const Specimen s = beam();
  for (const int sub : {1, 2, 3}) {
    PlacementOptions o;
    o.dMin = 0.003;
    o.dMax = 0.008;
    o.nodeSpacing = 0.003;
    o.interfaceSubdivision = sub;
    PlacementReport report;
    const GeneratorSet g = placeGenerators(s, o, &report);
    const BeamHexMesh mesh = buildBeamHexMesh(s, report, 0.005);
    // placeGenerators adds the interface particles side by side in fine grid order, x = -w/2
    // first; the FE node (j, k) is the particle (sub j, sub k).
    std::vector<Vec3> aux;
    for (std::size_t i = 0; i < g.size(); ++i)
      if (g.kinds[i] == GeneratorKind::InterfaceNode) aux.push_back(g.positions[i]);
    const int ny = report.interfaceGrid[0] - 1, nz = report.interfaceGrid[1] - 1, nyf = sub * ny, nzf = sub * nz;
    ASSERT_EQ(aux.size(), static_cast<std::size_t>(2 * (nyf + 1) * (nzf + 1)));
    ASSERT_EQ(mesh.interfaceNodes[0].size(), static_cast<std::size_t>((ny + 1) * (nz + 1)));
    for (int side = 0; side < 2; ++side)
      for (int k = 0; k <= nz; ++k)
        for (int j = 0; j <= ny; ++j) {
          const auto& p = mesh.nodes[static_cast<std::size_t>(mesh.interfaceNodes[static_cast<std::size_t>(side)][static_cast<std::size_t>(j + (ny + 1) * k)])];
          const auto& q = aux[static_cast<std::size_t>(side * (nyf + 1) * (nzf + 1) + sub * j + (nyf + 1) * sub * k)];
          const double d = std::sqrt(std::pow(p[0] - q[0], 2) + std::pow(p[1] - q[1], 2) + std::pow(p[2] - q[2], 2));
          EXPECT_LT(d, 1e-7) << "subdivision " << sub << ", side " << side << ", node " << j << ", " << k;  // the particles sit 1e-6 inside
        }
  }
}

TEST(BeamHexMesh, ElementsFillTheBeamOutsideTheBandWithPositiveJacobians) {
  const Specimen s = beam();
  PlacementReport report;
  report.interfaceGrid = {9, 9};
  const BeamHexMesh mesh = buildBeamHexMesh(s, report, 0.005);
  const double volume = meshVolume(mesh);
  EXPECT_NEAR(volume / ((s.totalLength() - s.bandWidth) * s.depth * s.thickness), 1.0, 1e-12);
  for (int side = 0; side < 2; ++side) {
    ASSERT_EQ(mesh.supportNodes[static_cast<std::size_t>(side)].size(), 9u);
    for (int n : mesh.supportNodes[static_cast<std::size_t>(side)]) {
      EXPECT_NEAR(std::fabs(mesh.nodes[static_cast<std::size_t>(n)][0]), 0.5 * s.span, 1e-15);
      EXPECT_EQ(mesh.nodes[static_cast<std::size_t>(n)][1], 0.0);
    }
  }
  Specimen prism;
  prism.kind = Specimen::Kind::Prism;
  EXPECT_THROW(buildBeamHexMesh(prism, report, 0.005), std::invalid_argument);
}

// Graded along x: Element Size at the band, each element at most `ratio` times the one before
// (within the rescaling that lands on the support line), none above the maximum, the support a
// node line, the volume exact, and far fewer elements than the uniform mesh of a long beam.
TEST(BeamHexMesh, GradedMeshGrowsAwayFromTheBandAndKeepsTheSupportLine) {
  Specimen s = beam();
  s.depth = 0.215;  // a B beam's length: the FE blocks are long enough to grade
  s.span = 2.176 * s.depth;
  s.overhang = 0.112 * s.depth;
  s.bandWidth = 0.1075;
  PlacementReport report;
  report.interfaceGrid = {9, 9};
  const BeamHexMesh uniform = buildBeamHexMesh(s, report, 0.005);
  const BeamHexMesh graded = buildBeamHexMesh(s, report, 0.005, {1.3, 0.02});
  EXPECT_LT(3 * graded.elements.size(), uniform.elements.size());
  // Node x of the right block along its first row, from the interface outwards.
  std::vector<double> xs;
  for (const auto& p : graded.nodes)
    if (p[0] > 0 && p[1] == 0 && p[2] == 0) xs.push_back(p[0]);
  std::sort(xs.begin(), xs.end());
  ASSERT_GT(xs.size(), 4u);
  EXPECT_NEAR(xs.front(), 0.5 * s.bandWidth, 1e-15);
  EXPECT_NEAR(xs.back(), 0.5 * s.totalLength(), 1e-15);
  EXPECT_NE(std::find_if(xs.begin(), xs.end(), [&](double x) { return std::fabs(x - 0.5 * s.span) < 1e-15; }), xs.end());
  for (std::size_t i = 1; i < xs.size(); ++i) {
    const double length = xs[i] - xs[i - 1];
    EXPECT_LE(length, 0.02 * 1.5) << i;  // the cap, rescaled by at most half an element
    if (i == 1) EXPECT_NEAR(length, 0.005, 0.0025);
    if (i >= 2 && xs[i - 1] < 0.5 * s.span - 1e-12) EXPECT_LE(length / (xs[i - 1] - xs[i - 2]), 1.3 + 1e-9) << i;
  }
  EXPECT_NEAR(meshVolume(graded) / ((s.totalLength() - s.bandWidth) * s.depth * s.thickness), 1.0, 1e-12);
  EXPECT_EQ(graded.supportNodes[0].size(), 9u);
  EXPECT_THROW(buildBeamHexMesh(s, report, 0.005, {0.9, 0.02}), std::invalid_argument);
  EXPECT_THROW(buildBeamHexMesh(s, report, 0.005, {1.3, 0.004}), std::invalid_argument);
}
