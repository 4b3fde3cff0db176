#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>

#include "mesofrac/core/meso_structure.hpp"

using namespace mesofrac::core;

namespace {
Specimen prism() {
  Specimen s;
  s.kind = Specimen::Kind::Prism;
  s.length = 0.05;
  s.depth = 0.04;
  s.thickness = 0.03;
  return s;
}

Specimen notchedBeam() {
  Specimen s;  // a size-D beam cut short: D = 40 mm, band 40 mm, a0 = 0.3 D
  s.depth = 0.04;
  s.thickness = 0.04;
  s.span = 0.087;
  s.overhang = 0.005;
  s.bandWidth = 0.04;
  s.notchDepth = 0.012;
  return s;
}

PlacementOptions options(std::uint64_t seed) {
  PlacementOptions o;
  o.dMin = 0.003;
  o.dMax = 0.008;
  o.aggregateFraction = 0.7;
  o.nodeSpacing = 0.003;
  o.interfaceSpacing = 0.005;
  o.seed = seed;
  return o;
}

double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
}  // namespace

TEST(MesoStructure, CellVolumesSumToTheSpecimenAndFacetsArePerpendicular) {
  for (const Specimen& s : {prism(), notchedBeam()}) {
    const MesoStructure m = buildMesoStructure(s, options(3));
    double sum = 0;
    for (double v : m.cellVolumes) sum += v;
    EXPECT_NEAR(sum / s.discreteBox().volume(), 1.0, 1e-9);
    EXPECT_GT(m.facets.size(), 1000u);
    for (const auto& f : m.facets) {
      const auto& a = m.generators.positions[static_cast<std::size_t>(f.first)];
      const auto& b = m.generators.positions[static_cast<std::size_t>(f.second)];
      const Vec3 d{b[0] - a[0], b[1] - a[1], b[2] - a[2]};
      const double l = norm(d);
      EXPECT_NEAR(f.length, l, 1e-15);
      // The normal is the connecting direction (parallel to the contact, 1e-10).
      const Vec3 cr{f.normal[1] * d[2] - f.normal[2] * d[1], f.normal[2] * d[0] - f.normal[0] * d[2],
                    f.normal[0] * d[1] - f.normal[1] * d[0]};
      EXPECT_LT(norm(cr) / l, 1e-10);
      // Every polygon vertex lies in the plane perpendicular to the connection: the normal is
      // parallel to the contact.
      for (const auto& v : f.polygon) {
        const double off = ((v[0] - a[0]) * d[0] + (v[1] - a[1]) * d[1] + (v[2] - a[2]) * d[2]) / l - f.firstDistance;
        EXPECT_LT(std::fabs(off), 1e-12 * l);
      }
      EXPECT_GT(f.area, 0);
    }
  }
}

TEST(MesoStructure, SameSeedSameGeometryBitForBit) {
  const MesoStructure a = buildMesoStructure(notchedBeam(), options(5));
  const MesoStructure b = buildMesoStructure(notchedBeam(), options(5));
  ASSERT_EQ(a.generators.positions, b.generators.positions);
  ASSERT_EQ(a.facets.size(), b.facets.size());
  for (std::size_t i = 0; i < a.facets.size(); ++i) {
    EXPECT_EQ(a.facets[i].first, b.facets[i].first);
    EXPECT_EQ(a.facets[i].second, b.facets[i].second);
    EXPECT_EQ(a.facets[i].area, b.facets[i].area);
    EXPECT_EQ(a.facets[i].centroid, b.facets[i].centroid);
  }
  const MesoStructure c = buildMesoStructure(notchedBeam(), options(6));
  EXPECT_NE(a.generators.positions, c.generators.positions);
}

TEST(MesoStructure, GrainsLieInsideAndKeepTheGap) {
  const PlacementOptions o = options(7);
  const MesoStructure m = buildMesoStructure(prism(), o);
  const Box box = prism().discreteBox();
  std::vector<std::size_t> grains;
  for (std::size_t i = 0; i < m.generators.size(); ++i)
    if (m.generators.kinds[i] == GeneratorKind::Grain) grains.push_back(i);
  EXPECT_EQ(grains.size(), m.placement.grainsPlaced);
  for (std::size_t gi : grains) EXPECT_TRUE(box.contains(m.generators.positions[gi], m.generators.radii[gi]));
  for (std::size_t a = 0; a < grains.size(); ++a)
    for (std::size_t b = a + 1; b < grains.size(); ++b) {
      const auto& p = m.generators.positions[grains[a]];
      const auto& q = m.generators.positions[grains[b]];
      const double d = norm({p[0] - q[0], p[1] - q[1], p[2] - q[2]});
      EXPECT_GT(d, (1 + o.gap) * (m.generators.radii[grains[a]] + m.generators.radii[grains[b]]));
    }
  // Nodes keep their clearance from every grain.
  for (std::size_t i = 0; i < m.generators.size(); ++i) {
    if (m.generators.kinds[i] == GeneratorKind::Grain) continue;
    for (std::size_t g : grains) {
      const auto& p = m.generators.positions[i];
      const auto& q = m.generators.positions[g];
      EXPECT_GT(norm({p[0] - q[0], p[1] - q[1], p[2] - q[2]}), m.generators.radii[g] + o.nodeClearance * o.dMin);
    }
  }
}

TEST(MesoStructure, GrainSizesFollowTheFullerCurve) {
  // Kolmogorov-Smirnov against the number cdf implied by the Fuller volume grading. Level 0.1 %:
  // critical value 1.949 / sqrt(n). Requires that placement did not jam (no size is missing).
  Specimen s = prism();
  s.length = 0.08;
  s.depth = 0.08;
  s.thickness = 0.06;
  PlacementOptions o = options(11);
  o.aggregateFraction = 0.6;
  PlacementReport report;
  const GeneratorSet g = placeGenerators(s, o, &report);
  ASSERT_FALSE(report.jammed) << report.summary();
  std::vector<double> d;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (g.kinds[i] == GeneratorKind::Grain) d.push_back(2 * g.radii[i]);
  std::sort(d.begin(), d.end());
  const FullerGrading grading(o.dMin, o.dMax);
  const double n = static_cast<double>(d.size());
  ASSERT_GT(n, 300);
  double ks = 0;
  for (std::size_t i = 0; i < d.size(); ++i)
    ks = std::max({ks, std::fabs(grading.numberCdf(d[i]) - i / n), std::fabs(grading.numberCdf(d[i]) - (i + 1) / n)});
  EXPECT_LT(ks, 1.949 / std::sqrt(n));
  EXPECT_NEAR(report.reachedFraction, report.targetFraction, 3 * o.dMax * o.dMax * o.dMax / s.discreteBox().volume());
}

TEST(MesoStructure, NoContactCrossesTheNotch) {
  const MesoStructure m = buildMesoStructure(notchedBeam(), options(13));
  EXPECT_GT(m.removedNotchContacts, 0u);
  std::size_t crossingAbove = 0;
  for (const auto& f : m.facets) {
    const auto& a = m.generators.positions[static_cast<std::size_t>(f.first)];
    const auto& b = m.generators.positions[static_cast<std::size_t>(f.second)];
    EXPECT_FALSE(crossesNotch(a, b, m.specimen.notchDepth));
    crossingAbove += (a[0] < 0) != (b[0] < 0);
  }
  EXPECT_GT(crossingAbove, 10u);  // the ligament above the notch is connected
  EXPECT_GT(m.removedInterfaceContacts, 0u);
  const int sub = m.placement.interfaceSubdivision;
  EXPECT_EQ(sub, 1);  // automatic: 5 mm FE faces, 3 mm node spacing
  EXPECT_EQ(m.generators.count(GeneratorKind::InterfaceNode),
            static_cast<std::size_t>(2 * ((m.placement.interfaceGrid[0] - 1) * sub + 1) * ((m.placement.interfaceGrid[1] - 1) * sub + 1)));
}

// The part of an interface plane x = +-w/2 that grain cells reach: there the band has no contact
// with the FE region, a free crack. The cells' faces on each plane sum to D b exactly.
std::array<double, 2> uncoupledInterfaceFraction(const MesoStructure& m) {
  const Box box = m.specimen.discreteBox();
  std::array<double, 2> total{0, 0}, grain{0, 0};
  for (const auto& f : m.boundaryFaces)
    for (int side = 0; side < 2; ++side)
      if (std::fabs(f.centroid[0] - (side ? box.hi[0] : box.lo[0])) < 1e-9 * box.extent(0)) {
        total[static_cast<std::size_t>(side)] += f.area;
        if (m.generators.kinds[static_cast<std::size_t>(f.first)] != GeneratorKind::InterfaceNode)
          grain[static_cast<std::size_t>(side)] += f.area;
      }
  for (int side = 0; side < 2; ++side)
    EXPECT_NEAR(total[static_cast<std::size_t>(side)] / (box.extent(1) * box.extent(2)), 1.0, 1e-9);
  return {grain[0] / total[0], grain[1] / total[1]};
}

TEST(MesoStructure, InterfaceParticlesCoverTheInterfacePlanes) {
  PlacementOptions o = options(13);
  o.dMin = 0.002;
  o.dMax = 0.010;  // the EVSB grains and surface node spacing, on 5 mm FE faces
  o.nodeSpacing = 0.002;
  for (const int sub : {1, 0}) {
    o.interfaceSubdivision = sub;
    const MesoStructure m = buildMesoStructure(notchedBeam(), o);
    const auto uncoupled = uncoupledInterfaceFraction(m);
    std::printf("interface subdivision %d (%d): uncoupled fraction of the interface planes %.4f, %.4f\n", sub,
                m.placement.interfaceSubdivision, uncoupled[0], uncoupled[1]);
    if (sub == 0) EXPECT_EQ(m.placement.interfaceSubdivision, 2);  // automatic: 2.5 mm apart, >= the 2 mm node spacing
    for (double u : uncoupled) {
      if (sub == 1) EXPECT_GT(u, 0.2);  // the weak plane the subdivision removes: the test tells them apart
      else EXPECT_LT(u, 0.01);
    }
  }
  // Coarse grains (d_min 6 mm, 6 mm nodes, 8 mm FE faces): automatic is 1, and the grains' clearance
  // already keeps them off the plane.
  PlacementOptions coarse = options(4);
  coarse.dMin = 0.006;
  coarse.dMax = 0.010;
  coarse.nodeSpacing = 0.006;
  coarse.interfaceSpacing = 0.008;
  const MesoStructure m = buildMesoStructure(notchedBeam(), coarse);
  EXPECT_EQ(m.placement.interfaceSubdivision, 1);
  for (double u : uncoupledInterfaceFraction(m)) EXPECT_LT(u, 0.05);
}

TEST(MesoStructure, RejectsBadSpecimensAndPlacements) {
  auto message = [](auto&& f) {
    try {
      f();
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  Specimen s = notchedBeam();
  s.notchDepth = 0.05;
  EXPECT_NE(message([&] { validateSpecimen(s); }).find("notch depth"), std::string::npos);
  s = notchedBeam();
  s.bandWidth = 1.0;
  EXPECT_NE(message([&] { validateSpecimen(s); }).find("band width"), std::string::npos);
  s = notchedBeam();
  s.overhang = -0.01;
  EXPECT_NE(message([&] { validateSpecimen(s); }).find("overhang"), std::string::npos);
  s = notchedBeam();
  s.depth = 0;
  EXPECT_NE(message([&] { validateSpecimen(s); }).find("depth"), std::string::npos);
  PlacementOptions o = options(1);
  o.dMin = 0.01;
  EXPECT_NE(message([&] { validatePlacement(notchedBeam(), o); }).find("minimum grain diameter"), std::string::npos);
  o = options(1);
  o.dMin = 0.002;
  o.dMax = 0.010;
  o.aggregateFraction = 0.95;  // modelled 0.525, inflated by the 10 % gap 0.70 > 0.64
  EXPECT_NE(message([&] { validatePlacement(notchedBeam(), o); }).find("no placement can reach it"), std::string::npos);
  o = options(1);
  o.placementBandWidth = 0.03;  // narrower than the 40 mm band
  EXPECT_NE(message([&] { validatePlacement(notchedBeam(), o); }).find("placement band width"), std::string::npos);
  o.placementBandWidth = 0.2;  // longer than the beam (97 mm)
  EXPECT_NE(message([&] { validatePlacement(notchedBeam(), o); }).find("beam length"), std::string::npos);
  o.placementBandWidth = 0.05;
  EXPECT_NE(message([&] { validatePlacement(prism(), o); }).find("only a beam"), std::string::npos);
}

// A lean band with the grains of a wider one (PlacementOptions::placementBandWidth): every grain of
// the lean model is one of the wide model's, unchanged; every wide grain that lies inside the lean
// band farther than d_max from its planes is kept (the two share the meso-structure there); the
// lean model is a valid tessellation of its own box with its own interface planes.
TEST(MesoStructure, ALeanBandKeepsTheGrainsOfTheWideOne) {
  Specimen wide = notchedBeam();
  wide.bandWidth = 0.06;
  Specimen lean = notchedBeam();
  lean.bandWidth = 0.03;
  PlacementOptions o = options(21);
  const MesoStructure full = buildMesoStructure(wide, o);
  o.placementBandWidth = wide.bandWidth;
  const MesoStructure m = buildMesoStructure(lean, o);
  EXPECT_EQ(m.placement.placementBandWidth, 0.06);

  auto grains = [](const MesoStructure& s) {
    std::vector<std::array<double, 4>> g;
    for (std::size_t i = 0; i < s.generators.size(); ++i)
      if (s.generators.kinds[i] == GeneratorKind::Grain) g.push_back({s.generators.positions[i][0], s.generators.positions[i][1],
                                                                      s.generators.positions[i][2], s.generators.radii[i]});
    return g;
  };
  const auto fullGrains = grains(full), leanGrains = grains(m);
  ASSERT_GT(leanGrains.size(), 100u);
  for (const auto& g : leanGrains) {
    EXPECT_NE(std::find(fullGrains.begin(), fullGrains.end(), g), fullGrains.end()) << "a lean grain at x = " << g[0];
    EXPECT_LE(std::fabs(g[0]) + g[3], 0.015);
  }
  std::size_t interior = 0;
  for (const auto& g : fullGrains)
    if (std::fabs(g[0]) + g[3] < 0.015 - o.dMax) {
      ++interior;
      EXPECT_NE(std::find(leanGrains.begin(), leanGrains.end(), g), leanGrains.end()) << "an interior grain at x = " << g[0] << " is missing";
    }
  EXPECT_GT(interior, 50u);
  EXPECT_EQ(m.placement.grainsPlaced, leanGrains.size());
  EXPECT_EQ(m.placement.grainsOutsideBand, fullGrains.size() - leanGrains.size());

  // Its own interface planes at x = +-15 mm, on the full grid, and no node closer than the spacing.
  const int sub = m.placement.interfaceSubdivision;
  EXPECT_EQ(m.generators.count(GeneratorKind::InterfaceNode),
            static_cast<std::size_t>(2 * ((m.placement.interfaceGrid[0] - 1) * sub + 1) * ((m.placement.interfaceGrid[1] - 1) * sub + 1)));
  for (std::size_t i = 0; i < m.generators.size(); ++i) {
    EXPECT_LT(std::fabs(m.generators.positions[i][0]), 0.015 + 1e-12);
    if (m.generators.kinds[i] != GeneratorKind::InterfaceNode) continue;
    EXPECT_NEAR(std::fabs(m.generators.positions[i][0]), 0.015, 1e-7);
    // Grains keep r + clearance from the new interface nodes, as from every node of a placement.
    for (const auto& g : leanGrains) {
      const Vec3& p = m.generators.positions[i];
      EXPECT_GT(norm({p[0] - g[0], p[1] - g[1], p[2] - g[2]}), g[3] + o.nodeClearance * o.dMin);
    }
  }
  double volume = 0;
  for (double v : m.cellVolumes) volume += v;
  EXPECT_NEAR(volume / m.specimen.discreteBox().volume(), 1.0, 1e-10);
  EXPECT_GT(m.removedNotchContacts, 0u);
}

namespace {
// The number after `key:` in a shipped input (the first such line).
double yamlNumber(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  std::string line;
  while (std::getline(in, line)) {
    const auto at = line.find(key + ":");
    if (at != std::string::npos && line.find_first_not_of(' ') == at) return std::stod(line.substr(at + key.size() + 1));
  }
  ADD_FAILURE() << key << " not in " << path;
  return 0;
}
}  // namespace

// hooverBeam gives the geometry of every shipped examples/hoover input (to the 6 digits written),
// and refuses names outside A-D x a-e.
TEST(MesoStructure, HooverBeamsMatchTheShippedExamples) {
  int compared = 0;
  for (char size : std::string("ABCD"))
    for (char notch : std::string("abcde")) {
      const std::string name{size, notch};
      const std::string path = std::string(MESOFRAC_SOURCE_DIR) + "/examples/hoover/mesh_" + name + ".yaml";
      if (!std::ifstream(path)) continue;  // Cb and Db are not in the series
      const Specimen s = hooverBeam(name);
      EXPECT_NO_THROW(validateSpecimen(s)) << name;
      const std::pair<const char*, double> fields[] = {{"Depth", s.depth},        {"Thickness", s.thickness},
                                                      {"Span", s.span},          {"Overhang", s.overhang},
                                                      {"Notch Depth", s.notchDepth}, {"Band Width", s.bandWidth}};
      for (const auto& [key, value] : fields) EXPECT_NEAR(yamlNumber(path, key), value, 1e-6 * s.depth) << name << " " << key;
      ++compared;
    }
  EXPECT_EQ(compared, 18);
  for (const char* bad : {"", "B", "Ea", "Bf", "ba", "Baa"}) EXPECT_THROW(hooverBeam(bad), std::invalid_argument) << bad;
}
