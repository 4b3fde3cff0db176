#include "mesofrac/core/beam_hex_mesh.hpp"

#include <cmath>
#include <stdexcept>

namespace mesofrac::core {

namespace {
// Node x-coordinates of one block from the interface outwards: x0 = w/2 (or -w/2), through the
// support line, to the beam end; the support is a node line.
std::vector<double> blockCoordinates(double band, double support, double end, double h, const HexGrading& grading) {
  std::vector<double> xs{band};
  auto uniform = [&](double from, double to, double size) {
    if (to <= from) return;
    const int n = std::max(1, static_cast<int>(std::lround((to - from) / size)));
    for (int i = 1; i <= n; ++i) xs.push_back(from + (to - from) * i / n);
  };
  // Lengths h r^i (at most the maximum) until they cover the segment, then all scaled by the same
  // factor so that the last node lands on `to` (the count whose sum is nearest the length).
  auto graded = [&](double from, double to, double start) {
    if (to <= from) return start;
    std::vector<double> lengths;
    double sum = 0, next = start;
    while (sum < to - from) {
      lengths.push_back(next);
      sum += next;
      next = std::min(next * grading.ratio, grading.maximumSize);
    }
    if (lengths.size() > 1 && sum - (to - from) > (to - from) - (sum - lengths.back())) {
      sum -= lengths.back();
      lengths.pop_back();
    }
    double x = from;
    for (std::size_t i = 0; i + 1 < lengths.size(); ++i) xs.push_back(x += lengths[i] * (to - from) / sum);
    xs.push_back(to);
    return lengths.back() * (to - from) / sum;
  };
  if (grading.ratio == 1.0) {
    const double to = support > band ? support : end;
    uniform(band, to, h);
    if (support > band) uniform(support, end, h);
    return xs;
  }
  if (support > band) {
    const double last = graded(band, support, h);
    uniform(support, end, std::min(last, grading.maximumSize));  // the overhang, short
  } else {
    graded(band, end, h);
  }
  return xs;
}
}  // namespace

BeamHexMesh buildBeamHexMesh(const Specimen& s, const PlacementReport& report, double h, const HexGrading& grading) {
  if (s.kind != Specimen::Kind::ThreePointBendBeam || !(s.bandWidth < s.totalLength()))
    throw std::invalid_argument("hex mesh: only a beam whose discrete band is shorter than the beam has an FE region");
  const int ny = report.interfaceGrid[0] - 1, nz = report.interfaceGrid[1] - 1;
  if (ny < 1 || nz < 1) throw std::invalid_argument("hex mesh: the placement report has no interface grid");
  if (!(h > 0)) throw std::invalid_argument("hex mesh: the element size must be > 0");
  if (!(grading.ratio >= 1.0)) throw std::invalid_argument("hex mesh: the grading ratio must be >= 1");
  if (grading.ratio > 1.0 && !(grading.maximumSize >= h))
    throw std::invalid_argument("hex mesh: the maximum element size must be >= the element size");
  const std::vector<double> xs = blockCoordinates(0.5 * s.bandWidth, 0.5 * s.span, 0.5 * s.totalLength(), h, grading);
  BeamHexMesh mesh;
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? -1 : 1;
    const int first = static_cast<int>(mesh.nodes.size());
    const int nx = static_cast<int>(xs.size());
    auto id = [&](int i, int j, int k) { return first + i + nx * (j + (ny + 1) * k); };
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j)
        for (int i = 0; i < nx; ++i)
          mesh.nodes.push_back({sign * xs[static_cast<std::size_t>(i)], s.depth * j / ny, s.thickness * k / nz});
    for (int k = 0; k <= nz; ++k)
      for (int j = 0; j <= ny; ++j) mesh.interfaceNodes[static_cast<std::size_t>(side)].push_back(id(0, j, k));
    for (std::size_t i = 0; i < xs.size(); ++i)
      if (std::fabs(xs[i] - 0.5 * s.span) <= 1e-12 * s.totalLength())
        for (int k = 0; k <= nz; ++k) mesh.supportNodes[static_cast<std::size_t>(side)].push_back(id(static_cast<int>(i), 0, k));
    // Elements with positive orientation: local x runs away from the band on the right block and
    // towards it on the left one.
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i + 1 < nx; ++i) {
          const int a = side == 0 ? i + 1 : i, b = side == 0 ? i : i + 1;
          mesh.elements.push_back({id(a, j, k), id(b, j, k), id(b, j + 1, k), id(a, j + 1, k), id(a, j, k + 1),
                                   id(b, j, k + 1), id(b, j + 1, k + 1), id(a, j + 1, k + 1)});
        }
  }
  return mesh;
}

}  // namespace mesofrac::core
