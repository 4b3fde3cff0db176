// The random multiplier per contact of a run: a field library written as `mesofrac field` writes
// it, evaluated at the facet centroids, equals the direct evaluation and transformation of the same
// realization; points outside the grid, a missing file and a realization out of range are input
// errors naming their key.
#include <gtest/gtest.h>

#include <cstdio>

#include "mesofrac/run/facet_field.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/stochastic/distribution_io.hpp"
#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/field_library.hpp"
#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"

using namespace mesofrac;

namespace {

core::MesoStructure smallPrism() {
  core::Specimen s;
  s.kind = core::Specimen::Kind::Prism;
  s.length = 0.03;
  s.depth = 0.03;
  s.thickness = 0.03;
  core::PlacementOptions o;
  o.dMin = 0.004;
  o.dMax = 0.008;
  o.nodeSpacing = 0.005;
  o.seed = 3;
  return core::buildMesoStructure(s, o);
}

}  // namespace

TEST(FacetField, MultipliersAreTheLibraryRealizationAtTheCentroids) {
  const core::MesoStructure prism = smallPrism();
  stochastic::SeparableFieldOptions field;
  field.grid.origin = {-0.02, -0.005, -0.005};  // covers x in [-0.015, 0.015] (+ offset), y, z in [0, 0.03]
  field.grid.spacing = {0.005, 0.005, 0.005};
  field.grid.counts = {9, 9, 9};
  field.correlationLengths = {0.01, 0.01, 0.01};
  stochastic::FieldLibraryOptions options;
  options.realizations = 3;
  const auto library = stochastic::FieldLibrary::generate(field, options);
  const auto marginal = stochastic::GraftedGaussWeibull::fromWeibullTail(24, 0.486, 0.364, 0.25);
  const std::string file = "facet_field_library.h5";
  {
    io::Hdf5File out(file, io::Hdf5File::Mode::Create);
    library.save(out, "/field");
    stochastic::saveDistribution(out, "/field/marginal", marginal);
    out.close();
  }
  run::FacetFieldSpec spec;
  spec.libraryFile = file;
  spec.realization = 2;
  spec.offset = {-0.001, 0.0, 0.0};
  const std::vector<double> h = run::facetMultipliers(spec, prism, "mesofrac/Random Field");
  ASSERT_EQ(h.size(), prism.facets.size());
  std::vector<std::array<double, 3>> points;
  for (const auto& f : prism.facets) points.push_back({f.centroid[0] - 0.001, f.centroid[1], f.centroid[2]});
  const Eigen::MatrixXd g = stochastic::EoleEvaluator(library.decomposition(), false).evaluate(points, library.coefficients().col(2));
  double mean = 0;
  for (std::size_t k = 0; k < h.size(); ++k) {
    EXPECT_DOUBLE_EQ(h[k], marginal.fromStandardNormal(g(static_cast<Eigen::Index>(k), 0)));
    EXPECT_GT(h[k], 0.0);
    mean += h[k] / static_cast<double>(h.size());
  }
  EXPECT_GT(mean, 0.3);  // a realization of a field with mean 1 and CoV 0.25 over a few correlation lengths
  EXPECT_LT(mean, 1.7);
  // No field: H = 1 everywhere (an empty list).
  EXPECT_TRUE(run::facetMultipliers(run::FacetFieldSpec{}, prism, "mesofrac/Random Field").empty());

  // Errors name their key.
  auto expectError = [&](run::FacetFieldSpec bad, const std::string& key) {
    try {
      run::facetMultipliers(bad, prism, "mesofrac/Random Field");
      ADD_FAILURE() << "no error for " << key;
    } catch (const input::InputError& e) {
      EXPECT_NE(std::string(e.what()).find("mesofrac/Random Field/" + key), std::string::npos) << e.what();
    }
  };
  run::FacetFieldSpec outside = spec;
  outside.offset = {0.1, 0.0, 0.0};
  expectError(outside, "Offset");
  run::FacetFieldSpec realization = spec;
  realization.realization = 3;
  expectError(realization, "Realization");
  run::FacetFieldSpec missing = spec;
  missing.libraryFile = "no_such_library.h5";
  expectError(missing, "Library File");
  std::remove(file.c_str());
}
