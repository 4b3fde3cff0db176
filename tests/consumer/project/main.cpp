// An outside project using the installed mesofrac::stochastic: the EVSB 2015 marginal and a
// small separable field.
#include <cmath>
#include <cstdio>

#include <mesofrac/core/meso_structure.hpp>
#include <mesofrac/stochastic/eole_evaluator.hpp>
#include <mesofrac/stochastic/field_library.hpp>
#include <mesofrac/stochastic/grafted_gauss_weibull.hpp>

int main() {
  using namespace mesofrac::stochastic;
  const auto gw = GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  SeparableFieldOptions field;
  field.grid.spacing = {0.04 / 3, 0.04 / 3, 0.04 / 3};
  field.grid.counts = {10, 8, 3};
  field.correlationLengths = {0.04, 0.04, 0.04};
  FieldLibraryOptions options;
  options.realizations = 4;
  const FieldLibrary library = FieldLibrary::generate(field, options);
  const EoleEvaluator evaluator(library.decomposition(), true);
  const auto values = evaluator.evaluate({{0.05, 0.05, 0.01}}, library.coefficients());
  const double h = gw.fromStandardNormal(values(0, 0));
  // A small prism meso-structure.
  mesofrac::core::Specimen prism;
  prism.kind = mesofrac::core::Specimen::Kind::Prism;
  prism.length = prism.depth = prism.thickness = 0.03;
  mesofrac::core::PlacementOptions placement;
  placement.dMin = 0.003;
  placement.dMax = 0.008;
  const auto meso = mesofrac::core::buildMesoStructure(prism, placement);
  double volume = 0;
  for (double v : meso.cellVolumes) volume += v;
  std::printf("mean %.6f, modes %zu, H %.6f, contacts %zu, volume %.12g\n", gw.mean(),
              library.decomposition().modeCount(), h, meso.facets.size(), volume / 2.7e-5);
  return std::isfinite(h) && std::fabs(gw.mean() - 1) < 5e-3 && std::fabs(volume / 2.7e-5 - 1) < 1e-9 ? 0 : 1;
}
