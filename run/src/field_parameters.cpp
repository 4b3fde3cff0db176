#include "mesofrac/run/field_parameters.hpp"

#include <Teuchos_Array.hpp>
#include <limits>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/stochastic/grafted_gauss_weibull.hpp"

namespace mesofrac::run {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using input::Schema;

Teuchos::Array<double> triple(double a, double b, double c) { return Teuchos::tuple(a, b, c); }
Teuchos::Array<int> counts(int a, int b, int c) { return Teuchos::tuple(a, b, c); }

}  // namespace

void declareFieldParameters(Schema& schema) {
  Teuchos::ParameterList& field = schema.root().sublist("Field", false, "The random field H(x)");
  Schema::declare(field, "Correlation Lengths", triple(0.04, 0.04, 0.04),
                  "correlation length per axis (x, y, z) in the kernel exp(-(dx/lx)^2 - (dy/ly)^2 - (dz/lz)^2), m "
                  "(EVSB 2015: 0.04 and 0.08)",
                  input::realArray(3, 0, false, kInf, false));
  Schema::declare(field, "Trace Fraction", 0.99,
                  "keep the fewest eigenmodes whose eigenvalues sum to this fraction of the trace",
                  input::realInRange(0, false, 1, true));
  Schema::declare(field, "Normalize Variance", false,
                  "divide the Gaussian field by its EOLE standard deviation at each point, so its variance is exactly 1 "
                  "(the truncated EOLE variance is about 1 % low, up to 3 % at grid corners)",
                  input::boolean());
  Schema::declare(field, "Nataf Correction", std::string("Fitted Length"),
                  "how the kernel is assigned given the non-Gaussian marginal: 'Fitted Length' gives the Gaussian "
                  "field the lengths s * l_c with the one factor s that makes the correlation of H closest to "
                  "exp(-(d/l_c)^2) (separable; EVSB marginal: s = 1.0005, max error 4.1e-4 -> 1.3e-4); 'None' "
                  "assigns exp(-(d/l_c)^2) to the Gaussian field itself",
                  input::oneOf({"Fitted Length", "None"}));
  Teuchos::ParameterList& grid = field.sublist("Grid", false, "The EOLE grid (EVSB 2015: 79 x 59 x 14 nodes at l_c/3)");
  Schema::declare(grid, "Origin", triple(0, 0, 0), "coordinates of the first grid node, m", input::realArray(3, -kInf, false, kInf, false));
  Schema::declare(grid, "Node Counts", counts(79, 59, 14),
                  "number of grid nodes along x, y, z (1 makes the field constant along that axis)",
                  input::integerArray(3, 1, 100000));
  Schema::declare(grid, "Spacing Fraction", 1.0 / 3.0,
                  "grid spacing along each axis as a fraction of that axis' correlation length (EVSB 2015: 1/3)",
                  input::realInRange(0, false, 2, true));
  schema.require("Field/Grid/Node Counts", "field");
  Teuchos::ParameterList& marginal = field.sublist("Marginal", false, "The marginal distribution of H");
  Schema::declare(marginal, "Type", std::string("Grafted Gauss-Weibull"),
                  "'Grafted Gauss-Weibull' (EVSB 2015 Eq. 2) or 'Standard Normal' (the Gaussian field itself)",
                  input::oneOf({"Grafted Gauss-Weibull", "Standard Normal"}));
  Schema::declare(marginal, "Weibull Modulus", 24.0, "Weibull modulus m of the lower tail", input::positiveReal());
  Schema::declare(marginal, "Weibull Scale", 0.486, "Weibull scale s1 of the lower tail", input::positiveReal());
  Schema::declare(marginal, "Graft Point", 0.364, "graft point h_gr between the Weibull tail and the Gaussian core",
                  input::positiveReal());
  Schema::declare(marginal, "Gaussian Standard Deviation", 0.25,
                  "standard deviation delta_G of the Gaussian core (its mean follows from density continuity)",
                  input::positiveReal());

  Teuchos::ParameterList& real = schema.root().sublist("Realizations", false, "The library of field realizations");
  Schema::declare(real, "Count", 24, "number of realizations R (EVSB 2015: 24)", input::integerInRange(1, 100000));
  Schema::declare(real, "Sampling", std::string("LHS-mean"),
                  "how the standard normal coefficients of each mode are drawn",
                  input::oneOf({"LHS-mean", "LHS-median", "LHS-random", "Monte Carlo"}));
  Schema::declare(real, "Seed", 1, "seed of the random numbers (same seed, same realizations)",
                  input::integerInRange(0, std::numeric_limits<int>::max()));
  Teuchos::ParameterList& control = real.sublist("Correlation Control", false,
                                                 "Simulated-annealing reordering of the LHS coefficients of the leading modes");
  Schema::declare(control, "Annealed Modes", -1,
                  "number of leading modes decorrelated (-1: R - 1, beyond which a floor on the spurious correlation "
                  "makes reordering useless; 0: none)",
                  input::integerInRange(-1, 1000000));
  Schema::declare(control, "Stages", 100, "temperature levels", input::integerInRange(1, 100000));
  Schema::declare(control, "Trials Per Stage", 10.0, "trials per stage, per sample and variable", input::positiveReal());
  Schema::declare(control, "Cooling Factor", 0.9, "temperature ratio between stages", input::realInRange(0, false, 1, false));
  Schema::declare(control, "Objective Exponent", 2,
                  "p of the objective sum |R_ij - T_ij|^p (2: rms norm; larger even values approach the max norm)",
                  input::integerInRange(2, 16));
  Schema::declare(control, "Restarts", 500, "rounds of iterated descent after the annealing",
                  input::integerInRange(0, 1000000));

  Teuchos::ParameterList& eval = schema.root().sublist("Evaluation", false, "Where the realizations are evaluated");
  Schema::declare(eval, "Points", std::string("Field Grid"),
                  "'Field Grid' (the EOLE grid nodes), 'Grid' (the grid below) or 'File' (a points file)",
                  input::oneOf({"Field Grid", "Grid", "File"}));
  Schema::declare(eval, "Realizations", Teuchos::Array<int>{},
                  "indices (from 0) of the realizations to evaluate; empty: all", input::integerArray(-1, 0, 100000));
  Teuchos::ParameterList& egrid = eval.sublist("Grid", false, "An evaluation grid (used with Points: Grid)");
  Schema::declare(egrid, "Origin", triple(0, 0, 0), "first node, m", input::realArray(3, -kInf, false, kInf, false));
  Schema::declare(egrid, "Spacing", triple(0.005, 0.005, 0.005), "spacing along x, y, z, m",
                  input::realArray(3, 0, false, kInf, false));
  Schema::declare(egrid, "Node Counts", counts(10, 10, 1), "nodes along x, y, z",
                  input::integerArray(3, 1, 100000));
  Schema::declare(eval, "Points File", std::string("points.csv"),
                  "with Points: File, a text file of 'x y z' or 'x,y,z' lines (m), or an HDF5 file",
                  input::nonEmptyString());
  Schema::declare(eval, "Points Dataset", std::string("/points"),
                  "dataset of shape (n, 3) inside an HDF5 points file", input::nonEmptyString());

}

FieldJob fieldJobFromParameters(const Teuchos::ParameterList& p) {
  FieldJob job;
  const std::string root = p.name();
  const auto& field = p.sublist("Field");
  const auto& lengths = field.get<Teuchos::Array<double>>("Correlation Lengths");
  const auto& grid = field.sublist("Grid");
  const auto& origin = grid.get<Teuchos::Array<double>>("Origin");
  const auto& counts = grid.get<Teuchos::Array<int>>("Node Counts");
  const double fraction = grid.get<double>("Spacing Fraction");
  for (std::size_t d = 0; d < 3; ++d) {
    job.field.correlationLengths[d] = lengths[d];
    job.field.grid.origin[d] = origin[d];
    job.field.grid.counts[d] = counts[d];
    job.field.grid.spacing[d] = fraction * lengths[d];
  }
  job.field.traceFraction = field.get<double>("Trace Fraction");
  job.normalizeVariance = field.get<bool>("Normalize Variance");
  job.fitNatafLength = field.get<std::string>("Nataf Correction") == "Fitted Length";
  if (job.field.grid.nodeCount() > 50'000'000)
    throw input::InputError(root + "/Field/Grid/Node Counts", std::to_string(job.field.grid.nodeCount()) + " nodes",
                            "at most 50,000,000 grid nodes are allowed");

  const auto& marginal = field.sublist("Marginal");
  if (marginal.get<std::string>("Type") == "Standard Normal") {
    job.marginal = std::make_shared<stochastic::StandardNormalDistribution>();
  } else {
    try {
      job.marginal = std::make_shared<stochastic::GraftedGaussWeibull>(stochastic::GraftedGaussWeibull::fromWeibullTail(
          marginal.get<double>("Weibull Modulus"), marginal.get<double>("Weibull Scale"),
          marginal.get<double>("Graft Point"), marginal.get<double>("Gaussian Standard Deviation")));
    } catch (const std::invalid_argument& e) {
      throw input::InputError(root + "/Field/Marginal", "these parameters", e.what());
    }
  }

  const auto& real = p.sublist("Realizations");
  job.library.realizations = real.get<int>("Count");
  const std::string sampling = real.get<std::string>("Sampling");
  if (sampling == "Monte Carlo") {
    job.library.sampling = stochastic::CoefficientSampling::MonteCarlo;
  } else {
    job.library.sampling = stochastic::CoefficientSampling::LatinHypercube;
    job.library.stratumRule = stochastic::stratumRuleFromName(sampling.substr(4));
  }
  job.library.seed = static_cast<std::uint64_t>(real.get<int>("Seed"));
  const auto& control = real.sublist("Correlation Control");
  job.library.annealedModes = control.get<int>("Annealed Modes");
  job.library.annealing.stages = control.get<int>("Stages");
  job.library.annealing.trialsPerStagePerEntry = control.get<double>("Trials Per Stage");
  job.library.annealing.coolingFactor = control.get<double>("Cooling Factor");
  job.library.annealing.objectiveExponent = control.get<int>("Objective Exponent");
  job.library.annealing.restarts = control.get<int>("Restarts");
  if (job.library.annealing.objectiveExponent % 2 != 0)
    throw input::InputError(root + "/Realizations/Correlation Control/Objective Exponent",
                            std::to_string(job.library.annealing.objectiveExponent), "must be an even integer");

  const auto& eval = p.sublist("Evaluation");
  const std::string points = eval.get<std::string>("Points");
  if (points == "Field Grid") {
    job.evaluation.kind = EvaluationSpec::Kind::FieldGrid;
    job.evaluation.grid = job.field.grid;
  } else if (points == "Grid") {
    job.evaluation.kind = EvaluationSpec::Kind::Grid;
    const auto& g = eval.sublist("Grid");
    for (std::size_t d = 0; d < 3; ++d) {
      job.evaluation.grid.origin[d] = g.get<Teuchos::Array<double>>("Origin")[d];
      job.evaluation.grid.spacing[d] = g.get<Teuchos::Array<double>>("Spacing")[d];
      job.evaluation.grid.counts[d] = g.get<Teuchos::Array<int>>("Node Counts")[d];
    }
    if (job.evaluation.grid.nodeCount() > 50'000'000)
      throw input::InputError(root + "/Evaluation/Grid/Node Counts",
                              std::to_string(job.evaluation.grid.nodeCount()) + " nodes",
                              "at most 50,000,000 evaluation points are allowed");
  } else {
    job.evaluation.kind = EvaluationSpec::Kind::PointsFile;
    job.evaluation.pointsFile = eval.get<std::string>("Points File");
    job.evaluation.pointsDataset = eval.get<std::string>("Points Dataset");
  }
  for (int r : eval.get<Teuchos::Array<int>>("Realizations")) {
    if (r >= job.library.realizations)
      throw input::InputError(root + "/Evaluation/Realizations", std::to_string(r),
                              "each index must be below Realizations/Count = " + std::to_string(job.library.realizations));
    job.evaluation.realizations.push_back(r);
  }
  if (job.evaluation.realizations.empty())
    for (int r = 0; r < job.library.realizations; ++r) job.evaluation.realizations.push_back(r);

  job.output = outputFromParameters(p);
  return job;
}

}  // namespace mesofrac::run
