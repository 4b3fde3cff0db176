// Shared set-up of the small D = 40 mm beams of the coupling tests (coarseGrains: the beam of
// tests/app/run_tiny.yaml): coarse grains, so a run into cracking takes seconds, and the discrete
// constants calibrated to the FE region's concrete.
#pragma once

#include "mesofrac/core/generator_placement.hpp"
#include "mesofrac/core/specimen.hpp"
#include "mesofrac/coupling/discrete_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"

namespace mesofrac::coupling::test {

// The tiny Hoover-like beam of the coupling and run tests: D = b = 40 mm, S = 2.176 D, overhang
// 0.112 D, with the given discrete band and notch depth.
inline core::Specimen tinyBeam(double bandWidth, double notchDepth = 0, double overhang = 0.00448) {
  core::Specimen s;
  s.depth = 0.04;
  s.thickness = 0.04;
  s.span = 0.08704;
  s.overhang = overhang;
  s.bandWidth = bandWidth;
  s.notchDepth = notchDepth;
  return s;
}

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

// Linear solver settings with factors renewed by the iteration limit (Factor Reuse: Iteration
// Limit), the rule these tests were written for; the run's default weighs renewal by cost.
inline LinearSolverSettings iterationLimitSettings(LinearSolverChoice choice, double tolerance, int maxIterations, int reuseFactors = 0) {
  LinearSolverSettings s;
  s.choice = choice;
  s.tolerance = tolerance;
  s.maxIterations = maxIterations;
  s.reuseFactors = reuseFactors;
  s.factorReuse = LinearSolverSettings::FactorReuse::IterationLimit;
  // The iteration counts these tests reason about are those of exact (double) factors.
  s.factorPrecision = LinearSolverSettings::FactorPrecision::Double;
  return s;
}

}  // namespace mesofrac::coupling::test
