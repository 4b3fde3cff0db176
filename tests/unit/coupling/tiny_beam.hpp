// Shared set-up of the small D = 40 mm beams of the coupling tests (coarseGrains: the beam of
// tests/app/run_tiny.yaml): coarse grains, so a run into cracking takes seconds, and the discrete
// constants calibrated to the FE region's concrete.
#pragma once

#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/coupling/discrete_model.hpp"

namespace mesofrac::coupling::test {

// Grains 6-10 mm, 6 mm surface nodes and 8 mm interface nodes, seed 4 (as run_tiny.yaml); the
// hex8 region of these beams has 8 mm elements.
inline core::PlacementOptions coarseGrains() {
  core::PlacementOptions o;
  o.dMin = 0.006;
  o.dMax = 0.010;
  o.nodeSpacing = 0.006;
  o.interfaceSpacing = 0.008;
  o.seed = 4;
  return o;
}
constexpr double kCoarseElementSize = 0.008;

// Discrete constants calibrated to E = 36.5 GPa, nu = 0.19 (mesofrac calibrate on a prism), so the
// band and the FE region are about equally stiff.
inline ElasticConstants calibratedConstants() {
  ElasticConstants c;
  c.matrixModulus = 29.1e9;
  c.aggregateModulus = 3 * c.matrixModulus;
  c.alpha = 0.266;
  return c;
}
constexpr double kFeModulus = 36.5e9, kFePoissonRatio = 0.19;

}  // namespace mesofrac::coupling::test
