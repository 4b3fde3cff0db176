// The only translation unit that includes CGAL.
#ifdef _TKLU_INTERNAL_H
#error "KLU2 macros visible: do not include Amesos2/Stratimikos headers in a CGAL translation unit"
#endif
#include "mesofrac/geometry/power_tessellation.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_3.h>
#include <CGAL/Regular_triangulation_cell_base_3.h>
#include <CGAL/Regular_triangulation_vertex_base_3.h>
#include <CGAL/Triangulation_data_structure_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mesofrac::geometry {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb0 = CGAL::Regular_triangulation_vertex_base_3<K>;
using Vb = CGAL::Triangulation_vertex_base_with_info_3<long, K, Vb0>;
using Cb = CGAL::Regular_triangulation_cell_base_3<K>;
using Tds = CGAL::Triangulation_data_structure_3<Vb, Cb>;
using Rt = CGAL::Regular_triangulation_3<K, Tds>;
using WeightedPoint = K::Weighted_point_3;
using BarePoint = K::Point_3;

Point sub(const Point& a, const Point& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Point cross(const Point& a, const Point& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Point& a, const Point& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Area and centroid of a planar convex polygon with unit normal n (fan from the first vertex).
void polygonAreaCentroid(const std::vector<Point>& poly, const Point& n, double& area, Point& centroid) {
  area = 0;
  centroid = {0, 0, 0};
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
    const double a = 0.5 * dot(cross(sub(poly[k], poly[0]), sub(poly[k + 1], poly[0])), n);
    area += a;
    for (std::size_t d = 0; d < 3; ++d) centroid[d] += a * (poly[0][d] + poly[k][d] + poly[k + 1][d]) / 3;
  }
  if (area != 0)
    for (auto& c : centroid) c /= area;
  if (area < 0) area = -area;
}

// A unique representation of the polygon, whatever cell the circulation started from: repeated
// vertices removed, counter-clockwise about n, starting at the lexicographically smallest vertex.
// (Makes the results bit-identical between runs.)
void canonicalize(std::vector<Point>& poly, const Point& n) {
  std::vector<Point> unique;
  for (const auto& v : poly)
    if (unique.empty() || v != unique.back()) unique.push_back(v);
  while (unique.size() > 1 && unique.front() == unique.back()) unique.pop_back();
  double orientation = 0;
  for (std::size_t k = 1; k + 1 < unique.size(); ++k)
    orientation += dot(cross(sub(unique[k], unique[0]), sub(unique[k + 1], unique[0])), n);
  if (orientation < 0) std::reverse(unique.begin(), unique.end());
  const auto first = std::min_element(unique.begin(), unique.end());
  std::rotate(unique.begin(), first, unique.end());
  poly.swap(unique);
}

}  // namespace

PowerTessellation computeMirroredPowerTessellation(const std::vector<Point>& positions, const std::vector<double>& radii,
                                                   const Point& lo, const Point& hi, double areaTolerance) {
  const long n = static_cast<long>(positions.size());
  if (radii.size() != positions.size()) throw std::invalid_argument("power tessellation: one radius per generator");
  // Copy c = 0 is the original; c = 1 + 2 d + s is the mirror across face (axis d, side s).
  std::vector<std::pair<WeightedPoint, long>> points;
  points.reserve(static_cast<std::size_t>(7 * n));
  for (long c = 0; c < 7; ++c)
    for (long i = 0; i < n; ++i) {
      Point p = positions[static_cast<std::size_t>(i)];
      if (c > 0) {
        const int d = static_cast<int>((c - 1) / 2);
        const double plane = (c - 1) % 2 == 0 ? lo[static_cast<std::size_t>(d)] : hi[static_cast<std::size_t>(d)];
        p[static_cast<std::size_t>(d)] = 2 * plane - p[static_cast<std::size_t>(d)];
      }
      const double r = radii[static_cast<std::size_t>(i)];
      points.emplace_back(WeightedPoint(BarePoint(p[0], p[1], p[2]), r * r), c * n + i);
    }
  // The range insertion spatially sorts with CGAL's default random generator: reset it, so the
  // triangulation (and the order of everything below) is the same on every call and every rank.
  CGAL::get_default_random() = CGAL::Random(20150101);
  Rt rt(points.begin(), points.end());

  PowerTessellation out;
  out.cellVolumes.assign(static_cast<std::size_t>(n), 0.0);
  std::vector<char> present(static_cast<std::size_t>(n), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
    if (v->info() < n) present[static_cast<std::size_t>(v->info())] = 1;
  for (long i = 0; i < n; ++i)
    if (!present[static_cast<std::size_t>(i)]) out.hiddenGenerators.push_back(static_cast<int>(i));

  std::vector<Point> polygon;
  for (auto e = rt.finite_edges_begin(); e != rt.finite_edges_end(); ++e) {
    const auto va = e->first->vertex(e->second), vb = e->first->vertex(e->third);
    long a = va->info(), b = vb->info();
    if (a >= n && b >= n) continue;  // mirror-mirror
    if (a >= n) std::swap(a, b);     // a is an original
    const bool boundary = b >= n;
    if (boundary && b % n != a) continue;  // original - mirror of another generator: zero area in exact arithmetic
    if (!boundary && b < a) std::swap(a, b);
    // The dual face: power centres of the cells around the edge, in circular order.
    polygon.clear();
    bool bounded = true;
    auto cell = rt.incident_cells(*e), done = cell;
    do {
      if (rt.is_infinite(cell)) {
        bounded = false;
        break;
      }
      const BarePoint c = rt.dual(cell);
      polygon.push_back({CGAL::to_double(c.x()), CGAL::to_double(c.y()), CGAL::to_double(c.z())});
    } while (++cell != done);
    if (!bounded) throw std::runtime_error("power tessellation: an unbounded face touches the box; mirroring failed");
    const auto& pa = a == va->info() ? va->point() : vb->point();
    const auto& pb = a == va->info() ? vb->point() : va->point();
    const Point xa{CGAL::to_double(pa.x()), CGAL::to_double(pa.y()), CGAL::to_double(pa.z())};
    const Point xb{CGAL::to_double(pb.x()), CGAL::to_double(pb.y()), CGAL::to_double(pb.z())};
    PowerFacet f;
    f.first = static_cast<int>(a);
    f.second = boundary ? -1 - static_cast<int>((b / n) - 1) : static_cast<int>(b);
    const Point d = sub(xb, xa);
    f.length = std::sqrt(dot(d, d));
    f.normal = {d[0] / f.length, d[1] / f.length, d[2] / f.length};
    const double wa = CGAL::to_double(pa.weight()), wb = CGAL::to_double(pb.weight());
    f.firstDistance = (f.length * f.length + wa - wb) / (2 * f.length);
    // The power centres are inexact constructions: put them exactly on the radical plane.
    for (auto& v : polygon) {
      const double off = dot(sub(v, xa), f.normal) - f.firstDistance;
      for (std::size_t k = 0; k < 3; ++k) v[k] -= off * f.normal[k];
    }
    canonicalize(polygon, f.normal);
    polygonAreaCentroid(polygon, f.normal, f.area, f.centroid);
    if (f.area <= areaTolerance * f.length * f.length) continue;
    f.polygon = polygon;
    (boundary ? out.boundaryFaces : out.facets).push_back(std::move(f));
  }
  auto byPair = [](const PowerFacet& x, const PowerFacet& y) {
    return x.first != y.first ? x.first < y.first : x.second < y.second;
  };
  std::sort(out.facets.begin(), out.facets.end(), byPair);
  std::sort(out.boundaryFaces.begin(), out.boundaryFaces.end(), byPair);
  // Cell volumes (pyramids A h / 3 on every face) summed in the sorted order, not CGAL's: its edge
  // order follows the memory addresses of its cells, so sums in that order differed in the last
  // bits between processes (and between a run and its restart) for the same generators.
  for (const PowerFacet& f : out.facets) {
    out.cellVolumes[static_cast<std::size_t>(f.first)] += f.area * f.firstDistance / 3;
    out.cellVolumes[static_cast<std::size_t>(f.second)] += f.area * (f.length - f.firstDistance) / 3;
  }
  for (const PowerFacet& f : out.boundaryFaces) out.cellVolumes[static_cast<std::size_t>(f.first)] += f.area * f.firstDistance / 3;
  return out;
}

}  // namespace mesofrac::geometry
