#include <gtest/gtest.h>

#include <cstdio>

#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/stochastic/eole_evaluator.hpp"
#include "mesofrac/stochastic/field_library.hpp"

using namespace mesofrac::stochastic;

namespace {
SeparableFieldOptions field() {
  SeparableFieldOptions o;
  const double h = 0.04 / 3;
  o.grid.origin = {-0.2, 0, 0};
  o.grid.spacing = {h, h, h};
  o.grid.counts = {31, 13, 4};
  o.correlationLengths = {0.04, 0.04, 0.04};
  return o;
}
}  // namespace

TEST(FieldLibrary, SameSeedSameNumbersOtherSeedOtherNumbers) {
  FieldLibraryOptions lo;
  lo.seed = 5;
  const auto a = FieldLibrary::generate(field(), lo);
  const auto b = FieldLibrary::generate(field(), lo);
  EXPECT_EQ(a.coefficients(), b.coefficients());
  lo.seed = 6;
  const auto c = FieldLibrary::generate(field(), lo);
  EXPECT_NE(a.coefficients(), c.coefficients());
}

TEST(FieldLibrary, LhsMeanColumnsAndAnnealedLeadingModes) {
  FieldLibraryOptions lo;
  lo.realizations = 24;
  const auto lib = FieldLibrary::generate(field(), lo);
  EXPECT_EQ(lib.annealedModeCount(), 23);
  const Eigen::MatrixXd& xi = lib.coefficients();
  for (Eigen::Index k = 0; k < xi.rows(); ++k) {
    EXPECT_NEAR(xi.row(k).sum(), 0.0, 1e-12);
    EXPECT_NEAR(xi.row(k).squaredNorm() / 24, 0.98676, 1e-5);
  }
  EXPECT_LT(lib.annealingReport().after.rms, 1e-2);
  EXPECT_GT(lib.annealingReport().before.rms, 5 * lib.annealingReport().after.rms);
}

TEST(FieldLibrary, SavedLibraryEvaluatesBitIdentically) {
  FieldLibraryOptions lo;
  lo.realizations = 6;
  const auto lib = FieldLibrary::generate(field(), lo);
  const std::string name = "test_field_library_roundtrip.h5";
  {
    mesofrac::io::Hdf5File file(name, mesofrac::io::Hdf5File::Mode::Create);
    lib.save(file, "/field");
    file.close();
  }
  mesofrac::io::Hdf5File file(name, mesofrac::io::Hdf5File::Mode::ReadOnly);
  const auto back = FieldLibrary::load(file, "/field");
  EXPECT_EQ(back.coefficients(), lib.coefficients());
  EXPECT_EQ(back.decomposition().modeCount(), lib.decomposition().modeCount());
  const std::vector<std::array<double, 3>> points{{0.01, 0.02, 0.03}, {-0.1, 0.1, 0.0}, {0.15, 0.0, 0.04}};
  const Eigen::MatrixXd v1 = EoleEvaluator(lib.decomposition(), true).evaluate(points, lib.coefficients());
  const Eigen::MatrixXd v2 = EoleEvaluator(back.decomposition(), true).evaluate(points, back.coefficients());
  EXPECT_EQ(v1, v2);
  EXPECT_EQ(back.options().seed, lo.seed);
  std::remove(name.c_str());
}
