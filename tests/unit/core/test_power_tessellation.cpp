#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "mesofrac/geometry/power_tessellation.hpp"

using namespace mesofrac::geometry;

namespace {
// Generators at the centres of a 3 x 3 x 3 lattice of unit cubes filling [0, 3]^3.
void lattice(std::vector<Point>& p, std::vector<double>& r, double radius) {
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        p.push_back({i + 0.5, j + 0.5, k + 0.5});
        r.push_back(radius);
      }
}
}  // namespace

TEST(PowerTessellation, RegularLatticeHasExactFacets) {
  for (double radius : {0.0, 0.3}) {
    std::vector<Point> p;
    std::vector<double> r;
    lattice(p, r, radius);
    const PowerTessellation t = computeMirroredPowerTessellation(p, r, {0, 0, 0}, {3, 3, 3});
    EXPECT_TRUE(t.hiddenGenerators.empty());
    ASSERT_EQ(t.facets.size(), 54u);  // 3 directions x 2 x 3 x 3 internal faces
    for (const auto& f : t.facets) {
      EXPECT_NEAR(f.area, 1.0, 1e-12);
      EXPECT_NEAR(f.length, 1.0, 1e-12);
      for (std::size_t d = 0; d < 3; ++d)
        EXPECT_NEAR(f.centroid[d], 0.5 * (p[static_cast<std::size_t>(f.first)][d] + p[static_cast<std::size_t>(f.second)][d]), 1e-12);
    }
    for (double v : t.cellVolumes) EXPECT_NEAR(v, 1.0, 1e-12);
    ASSERT_EQ(t.boundaryFaces.size(), 54u);  // 6 faces x 9 cells
    for (const auto& f : t.boundaryFaces) EXPECT_NEAR(f.area, 1.0, 1e-12);
  }
}

TEST(PowerTessellation, UnequalWeightsShiftTheRadicalPlane) {
  // Two generators in [0, 2] x [0, 1] x [0, 1]; the face sits at h = (l^2 + r1^2 - r2^2) / (2 l) from x1.
  const std::vector<Point> p{{0.5, 0.5, 0.5}, {1.5, 0.5, 0.5}};
  const std::vector<double> r{0.4, 0.2};
  const PowerTessellation t = computeMirroredPowerTessellation(p, r, {0, 0, 0}, {2, 1, 1});
  ASSERT_EQ(t.facets.size(), 1u);
  const double h = (1.0 + 0.16 - 0.04) / 2;
  EXPECT_NEAR(t.facets[0].firstDistance, h, 1e-14);
  EXPECT_NEAR(t.facets[0].centroid[0], 0.5 + h, 1e-12);
  EXPECT_NEAR(t.facets[0].area, 1.0, 1e-12);
  EXPECT_NEAR(t.cellVolumes[0], 0.5 + h, 1e-12);
  EXPECT_NEAR(t.cellVolumes[1], 1.5 - h, 1e-12);
}

TEST(PowerTessellation, HiddenGeneratorIsReported) {
  // A zero-weight point deep inside a big sphere's power range has an empty cell.
  const std::vector<Point> p{{0.5, 0.5, 0.5}, {0.55, 0.5, 0.5}, {1.5, 0.5, 0.5}};
  const std::vector<double> r{0.45, 0.0, 0.3};
  const PowerTessellation t = computeMirroredPowerTessellation(p, r, {0, 0, 0}, {2, 1, 1});
  ASSERT_EQ(t.hiddenGenerators.size(), 1u);
  EXPECT_EQ(t.hiddenGenerators[0], 1);
}

// The same generators give the same cells bit for bit, whatever the heap looks like: CGAL visits
// the edges in an order that follows the addresses of its cells, so the cell volumes are summed in
// the sorted facet order (summed in CGAL's order they differed in the last bits between a run and
// its restart, and with them the self-weight).
TEST(PowerTessellation, CellVolumesDoNotDependOnTheHeap) {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point> p;
  std::vector<double> r;
  for (int i = 0; i < 400; ++i) {
    p.push_back({4 * u(random), 2 * u(random), u(random)});
    r.push_back(0.05 + 0.05 * u(random));
  }
  const PowerTessellation first = computeMirroredPowerTessellation(p, r, {0, 0, 0}, {4, 2, 1});
  for (int round = 0; round < 5; ++round) {
    // Blocks of many sizes left allocated, some freed: the next triangulation's cells live elsewhere.
    std::vector<std::vector<char>> blocks;
    for (int k = 0; k < 2000; ++k) blocks.emplace_back(static_cast<std::size_t>(16 + (k * 7919 + round * 104729) % 5000));
    for (std::size_t k = 0; k < blocks.size(); k += 2) blocks[k].clear(), blocks[k].shrink_to_fit();
    const PowerTessellation again = computeMirroredPowerTessellation(p, r, {0, 0, 0}, {4, 2, 1});
    ASSERT_EQ(again.facets.size(), first.facets.size());
    ASSERT_EQ(again.cellVolumes.size(), first.cellVolumes.size());
    for (std::size_t i = 0; i < first.cellVolumes.size(); ++i) ASSERT_EQ(again.cellVolumes[i], first.cellVolumes[i]) << "cell " << i << " round " << round;
    for (std::size_t k = 0; k < first.facets.size(); ++k) ASSERT_EQ(again.facets[k].area, first.facets[k].area) << "facet " << k;
  }
}
