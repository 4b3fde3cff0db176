#pragma once
// The generators of the power tessellation: aggregate grains (Fuller sizes, random sequential
// addition, largest first, with a minimum gap) and zero-radius nodes on the specimen surface,
// on the notch faces and on the discrete band's interface planes (where the finite-element mesh
// puts its nodes: they become the auxiliary particles of the coupling). Nodes are placed first;
// grains keep a clearance from them so that no node can fall inside a grain (its power cell
// would be empty).
#include <cstdint>
#include <string>
#include <vector>

#include "mesofrac/core/fuller_grading.hpp"
#include "mesofrac/core/specimen.hpp"

namespace mesofrac::core {

enum class GeneratorKind : int { Grain = 0, SurfaceNode = 1, InterfaceNode = 2, NotchNode = 3 };

struct GeneratorSet {
  std::vector<Vec3> positions;
  std::vector<double> radii;  // 0 for nodes
  std::vector<GeneratorKind> kinds;

  std::size_t size() const { return positions.size(); }
  void add(const Vec3& p, double r, GeneratorKind k) {
    positions.push_back(p);
    radii.push_back(r);
    kinds.push_back(k);
  }
  std::size_t count(GeneratorKind k) const;
};

struct PlacementOptions {
  double dMin = 0.002, dMax = 0.010;  // m
  double fullerExponent = 0.5;
  double aggregateFraction = 0.7;     // v_a, all sizes; the modelled part is v_a (1 - (d_min/d_max)^n)
  double gap = 0.1;                   // centres farther apart than (1 + gap)(r_i + r_j)
  int attemptsPerGrain = 5000;        // consecutive failures that count as jamming
  double nodeSpacing = 0.002;         // minimum distance between surface nodes, m
  double nodeClearance = 0.55;        // grains keep r + clearance * d_min from every node
  double interfaceSpacing = 0.005;    // target FE node spacing on the interface planes, m
  // Auxiliary particles per FE element edge on the interface planes; those between FE nodes are
  // tied to the FE face (hanging nodes). With them at the FE nodes only (1), small grains reach the
  // plane between them, uncoupled to the FE (a weak plane: Hoover Ce cracked there). 0: automatic,
  // the largest s that keeps them nodeSpacing apart, as the surface nodes (grains keep clear of
  // every node, so a denser grid would empty a layer of the band).
  int interfaceSubdivision = 0;
  std::uint64_t seed = 1;
  // Beams: > band width places the grains and surface nodes as in a band this wide (the same
  // random draws) and keeps those of the narrower modelled band, so that models of different band
  // widths share one meso-structure (a lean model against the full one). 0: the band itself.
  double placementBandWidth = 0;
};

struct PlacementReport {
  std::size_t grainsRequested = 0, grainsPlaced = 0;
  double targetFraction = 0;   // modelled (coarse) grain volume fraction wanted
  double reachedFraction = 0;  // placed grain volume / discrete volume
  bool jammed = false;         // stopped because a grain found no place
  std::array<int, 2> interfaceGrid{0, 0};  // FE node counts along y and z on the interface planes
  int interfaceSubdivision = 1;            // interface particles per FE element edge (grid (n-1) s + 1), resolved
  double placementBandWidth = 0;           // > 0: the grains are those of a band this wide, restricted
  std::size_t grainsOutsideBand = 0;       // of those: left out, not fully inside the band or too near its planes
  std::string summary() const;
};

/// Places nodes and grains in the discrete part of the specimen. Deterministic for a seed; with
/// options.placementBandWidth > band width, the generators of the wider band that the band keeps
/// (every grain of the wider band that lies inside the band, clear of its interface planes).
GeneratorSet placeGenerators(const Specimen& specimen, const PlacementOptions& options, PlacementReport* report);

/// Checks the options against the specimen; throws std::invalid_argument naming the quantity.
void validatePlacement(const Specimen& specimen, const PlacementOptions& options);

}  // namespace mesofrac::core
