#include "mesofrac/core/generator_placement.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mesofrac/core/neighbour_grid.hpp"
#include "mesofrac/stochastic/random_engine.hpp"

namespace mesofrac::core {

namespace {

double distance(const Vec3& a, const Vec3& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Zero-radius nodes with a minimum spacing, kept in a neighbour grid.
class NodeSet {
 public:
  NodeSet(const Box& box, double spacing) : grid_(box, spacing), spacing_(spacing) {}
  bool free(const Vec3& p) const {
    bool ok = true;
    grid_.forEachNear(p, [&](int i) { ok = ok && distance(p, nodes_[static_cast<std::size_t>(i)]) >= spacing_; });
    return ok;
  }
  void add(const Vec3& p, GeneratorKind k) {
    grid_.insert(static_cast<int>(nodes_.size()), p);
    nodes_.push_back(p);
    kinds_.push_back(k);
  }
  const std::vector<Vec3>& nodes() const { return nodes_; }
  const std::vector<GeneratorKind>& kinds() const { return kinds_; }

 private:
  NeighbourGrid grid_;
  double spacing_;
  std::vector<Vec3> nodes_;
  std::vector<GeneratorKind> kinds_;
};

// 2-D random sequential addition of nodes on the rectangle {p[axis] = level} x [lo, hi] in the
// other two axes, until `failures` consecutive candidates are rejected.
template <class Excluded>
void fillRectangle(NodeSet& nodes, int axis, double level, const Vec3& lo, const Vec3& hi, GeneratorKind kind,
                   stochastic::RandomEngine& engine, int failures, Excluded&& excluded) {
  int misses = 0;
  while (misses < failures) {
    Vec3 p{};
    for (std::size_t d = 0; d < 3; ++d)
      p[d] = static_cast<int>(d) == axis ? level : lo[d] + engine.uniformOpen() * (hi[d] - lo[d]);
    if (!excluded(p) && nodes.free(p)) {
      nodes.add(p, kind);
      misses = 0;
    } else {
      ++misses;
    }
  }
}

// Points moved just inside a box, by 1e-6 of its smallest extent: where the nodes sit.
struct JustInside {
  Box box;
  double eps;
  explicit JustInside(const Box& b) : box(b), eps(1e-6 * std::min({b.extent(0), b.extent(1), b.extent(2)})) {}
  Vec3 operator()(Vec3 p) const {
    for (std::size_t d = 0; d < 3; ++d) p[d] = std::min(std::max(p[d], box.lo[d] + eps), box.hi[d] - eps);
    return p;
  }
};

// The interface planes x = +-w/2 of a beam band: a structured grid (the FE nodes there, with s
// auxiliary particles per FE element edge), side x = -w/2 first, fine grid order j + (nyf+1) k.
void addInterfacePlanes(NodeSet& nodes, const Box& box, const PlacementOptions& o, PlacementReport& report, const JustInside& inside) {
  const int ny = std::max(1, static_cast<int>(std::lround(box.extent(1) / o.interfaceSpacing)));
  const int nz = std::max(1, static_cast<int>(std::lround(box.extent(2) / o.interfaceSpacing)));
  report.interfaceGrid = {ny + 1, nz + 1};
  const double feSpacing = std::min(box.extent(1) / ny, box.extent(2) / nz);
  const int sub = o.interfaceSubdivision > 0 ? o.interfaceSubdivision
                                             : std::max(1, static_cast<int>(std::floor(feSpacing / o.nodeSpacing * (1 + 1e-9))));
  report.interfaceSubdivision = sub;
  const int nyf = ny * sub, nzf = nz * sub;
  for (double x : {box.lo[0], box.hi[0]})
    for (int k = 0; k <= nzf; ++k)
      for (int j = 0; j <= nyf; ++j)
        nodes.add(inside({x, box.lo[1] + box.extent(1) * j / nyf, box.lo[2] + box.extent(2) * k / nzf}),
                  GeneratorKind::InterfaceNode);
}

bool restrictsBand(const Specimen& s, const PlacementOptions& o) {
  return s.kind == Specimen::Kind::ThreePointBendBeam && o.placementBandWidth > s.bandWidth;
}

// Distance from p to the notch region |x| <= halfWidth, y <= depth (all z).
double distanceToNotch(const Vec3& p, double halfWidth, double depth) {
  const double dx = std::max(0.0, std::fabs(p[0]) - halfWidth);
  const double dy = std::max(0.0, p[1] - depth);
  return std::sqrt(dx * dx + dy * dy);
}

}  // namespace

std::size_t GeneratorSet::count(GeneratorKind k) const { return static_cast<std::size_t>(std::count(kinds.begin(), kinds.end(), k)); }

std::string PlacementReport::summary() const {
  std::ostringstream s;
  s.precision(4);
  s << grainsPlaced << " of " << grainsRequested << " grains placed, volume fraction " << reachedFraction << " of "
    << targetFraction << (jammed ? " (stopped: jammed, a grain found no free place)" : " (target reached)");
  if (placementBandWidth > 0)
    s << "; the grains of a " << placementBandWidth << " m band that lie inside this one (" << grainsOutsideBand << " left out)";
  return s.str();
}

void validatePlacement(const Specimen& specimen, const PlacementOptions& o) {
  const FullerGrading grading(o.dMin, o.dMax, o.fullerExponent);  // throws for d_min >= d_max
  auto fail = [](const std::string& m) { throw std::invalid_argument(m); };
  if (!(o.aggregateFraction > 0 && o.aggregateFraction < 1)) fail("aggregate volume fraction must lie in (0, 1)");
  if (!(o.gap >= 0)) fail("gap must be >= 0");
  const Box box = specimen.discreteBox();
  for (int d = 0; d < 3; ++d)
    if (box.extent(d) < o.dMax * (1 + o.gap)) {
      std::ostringstream s;
      s << "maximum grain diameter " << o.dMax << " does not fit the discrete region (extent " << box.extent(d)
        << " along axis " << d << ")";
      fail(s.str());
    }
  // Random close packing (0.64) of the spheres inflated by the gap bounds what any random
  // placement can reach.
  const double modelled = o.aggregateFraction * grading.modelledFraction();
  const double inflated = modelled * std::pow(1 + o.gap, 3);
  if (inflated > 0.64) {
    std::ostringstream s;
    s << "aggregate volume fraction " << o.aggregateFraction << " means a modelled grain fraction " << modelled
      << ", which with the gap " << o.gap << " fills " << inflated
      << " of the volume: beyond random close packing (0.64), no placement can reach it";
    fail(s.str());
  }
  if (!(o.nodeSpacing > 0)) fail("node spacing must be > 0");
  if (!(o.interfaceSpacing > 0)) fail("interface node spacing must be > 0");
  if (o.interfaceSubdivision < 0 || o.interfaceSubdivision > 8) fail("interface subdivision must be in 0..8 (0: automatic)");
  if (o.attemptsPerGrain < 1) fail("placement attempts must be >= 1");
  if (o.placementBandWidth != 0) {
    std::ostringstream s;
    s.precision(12);
    if (specimen.kind != Specimen::Kind::ThreePointBendBeam)
      s << "placement band width " << o.placementBandWidth << ": only a beam has a band to place grains for; use 0";
    else if (!(o.placementBandWidth >= specimen.bandWidth && o.placementBandWidth <= specimen.totalLength()))
      s << "placement band width " << o.placementBandWidth << " must be 0 or lie between the band width " << specimen.bandWidth
        << " and the beam length " << specimen.totalLength();
    if (!s.str().empty()) fail(s.str());
  }
}

namespace {

// The generators of the wider placement band that the modelled band keeps: its own interface
// planes (as placeGenerators puts them), the surface and notch nodes inside it that keep the node
// spacing from those planes, in their order, and every grain that lies wholly inside the band and
// keeps r + clearance from its interface nodes, in its order. The grains inside are thus those of
// the wider band's model: the two share the meso-structure away from the narrower band's planes.
GeneratorSet restrictToBand(const Specimen& specimen, const PlacementOptions& o, PlacementReport* reportOut) {
  Specimen wide = specimen;
  wide.bandWidth = o.placementBandWidth;
  PlacementOptions wideOptions = o;
  wideOptions.placementBandWidth = 0;
  PlacementReport wideReport;
  const GeneratorSet all = placeGenerators(wide, wideOptions, &wideReport);

  const Box box = specimen.discreteBox();
  const JustInside inside(box);
  const double eps = inside.eps;
  PlacementReport report = wideReport;
  report.placementBandWidth = o.placementBandWidth;
  NodeSet nodes(box, o.nodeSpacing);
  addInterfacePlanes(nodes, box, o, report, inside);
  const std::size_t interfaceCount = nodes.nodes().size();
  const double half = 0.5 * specimen.bandWidth;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all.kinds[i] == GeneratorKind::Grain || all.kinds[i] == GeneratorKind::InterfaceNode) continue;
    const Vec3& p = all.positions[i];
    if (std::fabs(p[0]) < half - eps && nodes.free(p)) nodes.add(p, all.kinds[i]);
  }
  const double clearance = o.nodeClearance * o.dMin;
  NeighbourGrid planeGrid(box, 0.5 * o.dMax + clearance);
  for (std::size_t i = 0; i < interfaceCount; ++i) planeGrid.insert(static_cast<int>(i), nodes.nodes()[i]);
  GeneratorSet out;
  double keptVolume = 0;
  std::size_t grains = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all.kinds[i] != GeneratorKind::Grain) continue;
    ++grains;
    const Vec3& c = all.positions[i];
    const double r = all.radii[i];
    bool keep = std::fabs(c[0]) + r <= half;
    if (keep)
      planeGrid.forEachNear(c, [&](int n) { keep = keep && distance(c, nodes.nodes()[static_cast<std::size_t>(n)]) > r + clearance; });
    if (!keep) continue;
    out.add(c, r, GeneratorKind::Grain);
    keptVolume += FullerGrading::grainVolume(2 * r);
  }
  report.grainsPlaced = out.size();
  report.grainsOutsideBand = grains - out.size();
  report.reachedFraction = keptVolume / box.volume();
  for (std::size_t i = 0; i < nodes.nodes().size(); ++i) out.add(nodes.nodes()[i], 0.0, nodes.kinds()[i]);
  if (reportOut) *reportOut = report;
  return out;
}

}  // namespace

GeneratorSet placeGenerators(const Specimen& specimen, const PlacementOptions& o, PlacementReport* reportOut) {
  validateSpecimen(specimen);
  validatePlacement(specimen, o);
  if (restrictsBand(specimen, o)) return restrictToBand(specimen, o, reportOut);
  const Box box = specimen.discreteBox();
  const JustInside inside(box);  // nodes sit just inside
  const double eps = inside.eps;
  const bool beam = specimen.kind == Specimen::Kind::ThreePointBendBeam;
  stochastic::RandomEngine engine(stochastic::RandomEngine::deriveSeed(o.seed, 10));
  PlacementReport report;
  NodeSet nodes(box, o.nodeSpacing);

  // No node or grain lies in the notch slot |x| < max(w_n/2, d_min/4), y < a0; its faces get their
  // own nodes (step 5).
  const double notchHalf = std::max(0.5 * specimen.notchWidth, 0.25 * o.dMin);
  auto inSlot = [&](const Vec3& p) { return specimen.hasNotch() && std::fabs(p[0]) < notchHalf && p[1] < specimen.notchDepth; };

  // 1. Interface planes x = +-w/2 of a beam band: a structured grid (the FE nodes there), edges and
  //    corners of those planes included.
  int firstEdgeAxis = 0;
  if (beam && specimen.bandWidth < specimen.totalLength()) {
    addInterfacePlanes(nodes, box, o, report, inside);
    firstEdgeAxis = 0;  // the x-edges still need nodes; y- and z-edges lie in the interface planes
  } else {
    // 2. Corners.
    for (double x : {box.lo[0], box.hi[0]})
      for (double y : {box.lo[1], box.hi[1]})
        for (double z : {box.lo[2], box.hi[2]}) nodes.add(inside({x, y, z}), GeneratorKind::SurfaceNode);
  }
  // 3. Edges: evenly spaced nodes along the 12 (or, for a band, the 4 x-directed) edges.
  for (int axis = firstEdgeAxis; axis < 3; ++axis) {
    if (beam && specimen.bandWidth < specimen.totalLength() && axis != 0) break;
    const int a = (axis + 1) % 3, b = (axis + 2) % 3;
    const double length = box.extent(axis);
    const int n = std::max(1, static_cast<int>(std::floor(length / o.nodeSpacing)));
    for (double pa : {box.lo[static_cast<std::size_t>(a)], box.hi[static_cast<std::size_t>(a)]})
      for (double pb : {box.lo[static_cast<std::size_t>(b)], box.hi[static_cast<std::size_t>(b)]})
        for (int i = 1; i < n; ++i) {
          Vec3 p{};
          p[static_cast<std::size_t>(axis)] = box.lo[static_cast<std::size_t>(axis)] + length * i / n;
          p[static_cast<std::size_t>(a)] = pa;
          p[static_cast<std::size_t>(b)] = pb;
          p = inside(p);
          if (!inSlot(p) && nodes.free(p)) nodes.add(p, GeneratorKind::SurfaceNode);
        }
  }
  // 4. Faces (the free ones): 2-D random sequential addition, none in the notch slot.
  const int failures = 200;
  for (int axis = 0; axis < 3; ++axis) {
    if (beam && axis == 0 && specimen.bandWidth < specimen.totalLength()) continue;  // interface planes
    for (bool high : {false, true}) {
      const double level = high ? box.hi[static_cast<std::size_t>(axis)] - eps : box.lo[static_cast<std::size_t>(axis)] + eps;
      Vec3 lo = box.lo, hi = box.hi;
      for (std::size_t d = 0; d < 3; ++d) {
        lo[d] += eps;
        hi[d] -= eps;
      }
      fillRectangle(nodes, axis, level, lo, hi, GeneratorKind::SurfaceNode, engine, failures, inSlot);
    }
  }
  // 5. Notch faces x = +-max(w_n/2, d_min/4), 0 <= y <= a0.
  if (specimen.hasNotch()) {
    for (double x : {-notchHalf, notchHalf})
      fillRectangle(nodes, 0, x, {x, box.lo[1] + eps, box.lo[2] + eps}, {x, specimen.notchDepth, box.hi[2] - eps},
                    GeneratorKind::NotchNode, engine, failures, [](const Vec3&) { return false; });
  }

  // 6. Grains, largest first, by random sequential addition.
  const FullerGrading grading(o.dMin, o.dMax, o.fullerExponent);
  report.targetFraction = o.aggregateFraction * grading.modelledFraction();
  std::vector<double> diameters = grading.drawDiameters(report.targetFraction * box.volume(), [&] { return engine.uniformOpen(); });
  report.grainsRequested = diameters.size();
  GeneratorSet out;
  const double clearance = o.nodeClearance * o.dMin;
  NeighbourGrid nodeGrid(box, 0.5 * o.dMax + clearance);
  for (std::size_t i = 0; i < nodes.nodes().size(); ++i) nodeGrid.insert(static_cast<int>(i), nodes.nodes()[i]);
  NeighbourGrid grainGrid(box, (1 + o.gap) * o.dMax);
  std::vector<Vec3> centres;
  std::vector<double> radii;
  double placedVolume = 0;
  for (double d : diameters) {
    const double r = 0.5 * d;
    bool placed = false;
    for (int attempt = 0; attempt < o.attemptsPerGrain && !placed; ++attempt) {
      Vec3 c{};
      for (std::size_t k = 0; k < 3; ++k) c[k] = box.lo[k] + r + engine.uniformOpen() * (box.extent(static_cast<int>(k)) - 2 * r);
      if (specimen.hasNotch() && distanceToNotch(c, notchHalf, specimen.notchDepth) <= r + clearance) continue;
      bool ok = true;
      nodeGrid.forEachNear(c, [&](int n) { ok = ok && distance(c, nodes.nodes()[static_cast<std::size_t>(n)]) > r + clearance; });
      if (!ok) continue;
      grainGrid.forEachNear(c, [&](int g) {
        ok = ok && distance(c, centres[static_cast<std::size_t>(g)]) > (1 + o.gap) * (r + radii[static_cast<std::size_t>(g)]);
      });
      if (!ok) continue;
      grainGrid.insert(static_cast<int>(centres.size()), c);
      centres.push_back(c);
      radii.push_back(r);
      placedVolume += FullerGrading::grainVolume(d);
      placed = true;
    }
    if (!placed) {
      report.jammed = true;
      break;
    }
  }
  report.grainsPlaced = centres.size();
  report.reachedFraction = placedVolume / box.volume();
  for (std::size_t i = 0; i < centres.size(); ++i) out.add(centres[i], radii[i], GeneratorKind::Grain);
  for (std::size_t i = 0; i < nodes.nodes().size(); ++i) out.add(nodes.nodes()[i], 0.0, nodes.kinds()[i]);
  if (reportOut) *reportOut = report;
  return out;
}

}  // namespace mesofrac::core
