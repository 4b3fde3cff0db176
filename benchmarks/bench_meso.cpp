// Meso-structure benchmark: grain placement and mirrored power tessellation for the Hoover beams
// (as in examples/hoover), with the same generators tessellated by voro++ (radical tessellation,
// container_poly, box walls) side by side.
//
//   bench_meso [Da Ca Ba Aa Ae ...]      (default: Da Ca Ba Aa Ae)
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "allocation_counter.hpp"
#include "mesofrac/core/meso_structure.hpp"
#ifdef MESOFRAC_HAVE_VORO
#include <voro++/voro++.hh>
#endif

using namespace mesofrac::core;
using Clock = std::chrono::steady_clock;

namespace {
double seconds(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Specimen hoover(char size, char notch) {
  const double depth = size == 'A' ? 0.5 : size == 'B' ? 0.215 : size == 'C' ? 0.093 : 0.04;
  const double alpha = notch == 'a' ? 0.3 : notch == 'b' ? 0.15 : notch == 'c' ? 0.075 : notch == 'd' ? 0.025 : 0.0;
  Specimen s;
  s.depth = depth;
  s.thickness = 0.04;
  s.span = 2.176 * depth;
  s.overhang = 0.112 * depth;
  s.bandWidth = std::min(s.totalLength(), std::max(0.08, depth / 2));  // as tools/make-hoover-examples.py
  s.notchDepth = alpha * depth;
  return s;
}

struct VoroResult {
  double seconds = 0;
  std::size_t contacts = 0;
  double maxVolumeDifference = 0;  // relative to the mean cell volume
  double volumeSum = 0;
};

#ifdef MESOFRAC_HAVE_VORO
VoroResult voroTessellate(const GeneratorSet& g, const Box& box, const std::vector<double>& ourVolumes) {
  VoroResult r;
  const auto start = Clock::now();
  const double n = static_cast<double>(g.size());
  const double cell = std::cbrt(box.volume() / n * 5);  // about 5 generators per block (voro++ advice)
  const int nx = std::max(1, static_cast<int>(box.extent(0) / cell)), ny = std::max(1, static_cast<int>(box.extent(1) / cell)),
            nz = std::max(1, static_cast<int>(box.extent(2) / cell));
  voro::container_poly con(box.lo[0], box.hi[0], box.lo[1], box.hi[1], box.lo[2], box.hi[2], nx, ny, nz, false, false,
                           false, 8);
  for (std::size_t i = 0; i < g.size(); ++i)
    con.put(static_cast<int>(i), g.positions[i][0], g.positions[i][1], g.positions[i][2], g.radii[i]);
  voro::c_loop_all loop(con);
  voro::voronoicell_neighbor c;
  std::vector<int> neighbours;
  std::vector<double> areas;
  std::vector<double> volumes(g.size(), 0.0);
  if (loop.start()) do
      if (con.compute_cell(c, loop)) {
        const int id = loop.pid();
        volumes[static_cast<std::size_t>(id)] = c.volume();
        c.neighbors(neighbours);
        c.face_areas(areas);
        for (std::size_t k = 0; k < neighbours.size(); ++k)
          if (neighbours[k] > id && areas[k] > 1e-12 * std::pow(volumes[static_cast<std::size_t>(id)], 2.0 / 3.0)) ++r.contacts;
      }
    while (loop.inc());
  r.seconds = seconds(start);
  const double mean = box.volume() / n;
  for (std::size_t i = 0; i < g.size(); ++i) {
    r.maxVolumeDifference = std::max(r.maxVolumeDifference, std::fabs(volumes[i] - ourVolumes[i]) / mean);
    r.volumeSum += volumes[i];
  }
  return r;
}
#endif
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> cases(argv + 1, argv + argc);
  if (cases.empty()) cases = {"Da", "Ca", "Ba", "Aa", "Ae"};
  PlacementOptions o;  // EVSB 2015 grains, v_a = 0.7, as the examples
  std::printf("| beam | grains (of wanted) | generators | contacts | placement [s] | tessellation [s] | heap peak of tessellation [MB] |"
              " voro++ [s] | voro++ contacts | max cell-volume difference | time ratio voro++ / mesofrac |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  std::vector<double> logN, logT;
  for (const auto& name : cases) {
    const Specimen s = hoover(name[0], name[1]);
    auto t0 = Clock::now();
    PlacementReport report;
    GeneratorSet g = placeGenerators(s, o, &report);
    const double placement = seconds(t0);
    const std::size_t before = mesofrac::bench::heapInUse();
    mesofrac::bench::resetHeapPeak();
    t0 = Clock::now();
    const MesoStructure m = tessellate(s, g);
    const double tessellation = seconds(t0);
    const double peak = (mesofrac::bench::heapPeak() - before) / 1e6;
    logN.push_back(std::log(static_cast<double>(g.size())));
    logT.push_back(std::log(tessellation));
    std::printf("| %s | %zu (%zu) | %zu | %zu | %.2f | %.2f | %.0f |", name.c_str(), report.grainsPlaced,
                report.grainsRequested, g.size(), m.facets.size(), placement, tessellation, peak);
#ifdef MESOFRAC_HAVE_VORO
    const VoroResult v = voroTessellate(g, s.discreteBox(), m.cellVolumes);
    std::printf(" %.2f | %zu | %.1e | %.2f |\n", v.seconds, v.contacts, v.maxVolumeDifference, v.seconds / tessellation);
#else
    std::printf(" - | - | - | - |\n");
#endif
    std::fflush(stdout);
  }
  if (logN.size() >= 2) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < logN.size(); ++i) {
      mx += logN[i] / logN.size();
      my += logT[i] / logN.size();
    }
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < logN.size(); ++i) {
      sxy += (logN[i] - mx) * (logT[i] - my);
      sxx += (logN[i] - mx) * (logN[i] - mx);
    }
    std::printf("tessellation time ~ generators^%.2f (least squares over the cases)\n", sxy / sxx);
  }
  return 0;
}
