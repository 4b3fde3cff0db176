#include "mesofrac/identify/identification_parameters.hpp"

#include <algorithm>

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::identify {

namespace {
using input::Schema;

const std::vector<std::string> kOptimizerNames = {"Nelder-Mead", "Subplex", "BOBYQA", "COBYLA"};
}  // namespace

const std::vector<std::string>& identifiableParameters() {
  static const std::vector<std::string> names = {"Tensile Strength", "Tensile Fracture Energy", "Matrix Modulus", "Alpha"};
  return names;
}

void declareIdentificationParameters(Schema& schema) {
  const IdentificationSpec d;
  const study::StudySpec sd;
  Teuchos::ParameterList& s = schema.root().sublist("Identify", false, "Identification of material parameters (`mesofrac identify`)");
  Schema::declare(s, "Base Input", std::string("none"),
                  "identify: the run input of the deep-notch Hoover geometries (as Study/Base Input); its Material values are "
                  "the starting point",
                  input::nonEmptyString());
  Schema::declare(s, "Shallow Base Input", std::string("same"), "identify: as Study/Shallow Base Input", input::nonEmptyString());
  Schema::declare(s, "Shallow Notch Ratio", sd.shallowNotchRatio, "identify: as Study/Shallow Notch Ratio",
                  input::realInRange(0, true, 1, false));
  Schema::declare(s, "Geometries", Teuchos::Array<std::string>(1, "Da"),
                  "identify: the geometries fitted (EVSB 2015: the deep-notch beams Aa, Ba, Ca, Da), Hoover names or run input "
                  "files (NAME.yaml, whose Material values are the starting point), each named in the measured file",
                  input::stringArray(true));
  Schema::declare(s, "Seeds", Teuchos::Array<int>(1, 1),
                  "identify: grain seeds; each evaluation runs every geometry with every seed and fits their means",
                  input::integerArray(-1, 0, 2147483647));
  Schema::declare(s, "Measured File", std::string("measured.csv"),
                  "identify: CSV with a header line and the columns geometry, mean_peak_load (N), mean_area (N m, under load-CMOD "
                  "to Area Opening), count (specimens)",
                  input::nonEmptyString());
  Teuchos::Array<std::string> parameters;
  parameters.push_back("Tensile Strength");
  parameters.push_back("Tensile Fracture Energy");
  Schema::declare(s, "Parameters", parameters,
                  "identify: the Material keys identified, of: Tensile Strength, Tensile Fracture Energy, Matrix Modulus, Alpha",
                  input::stringArray(true));
  Schema::declare(s, "Bounds Factor", d.boundsFactor,
                  "identify: each parameter stays within [x0 / factor, x0 * factor] of its starting value x0", input::realInRange(1, false, 100, true));
  Schema::declare(s, "Area Opening", sd.summary.areaOpening, "identify: the measured and modelled areas are under load-CMOD up to this opening, m",
                  input::positiveReal());
  Schema::declare(s, "Optimizer", std::string("Nelder-Mead"),
                  "identify: NLopt's derivative-free local optimizer: 'Nelder-Mead', 'Subplex', 'BOBYQA' or 'COBYLA' (on the "
                  "logarithms of the parameters)",
                  input::oneOf(kOptimizerNames));
  Schema::declare(s, "Relative Tolerance", d.relativeTolerance, "identify: stop when a step changes every parameter by less than this fraction",
                  input::realInRange(0, false, 1, false));
  Schema::declare(s, "Maximum Evaluations", d.maximumEvaluations, "identify: ensembles run at most (each runs every geometry and seed)",
                  input::integerInRange(1, 100000));
  Schema::declare(s, "Output File", d.outputFile, "identify: CSV of every evaluation (parameters, objective, means per geometry)",
                  input::nonEmptyString());
  schema.require("Identify/Measured File", "identify");
  schema.require("Identify/Geometries", "identify");
}

IdentificationSpec identificationSpecFromParameters(const Teuchos::ParameterList& effective) {
  const std::string root = effective.name() + "/Identify";
  const Teuchos::ParameterList& s = effective.sublist("Identify");
  IdentificationSpec spec;
  study::StudySpec& e = spec.ensemble;
  e.baseInput = s.get<std::string>("Base Input");
  const std::string shallow = s.get<std::string>("Shallow Base Input");
  e.shallowBaseInput = shallow == "same" ? e.baseInput : shallow;
  e.shallowNotchRatio = s.get<double>("Shallow Notch Ratio");
  const auto geometries = s.get<Teuchos::Array<std::string>>("Geometries");
  e.geometries.assign(geometries.begin(), geometries.end());
  const auto seeds = s.get<Teuchos::Array<int>>("Seeds");
  e.seeds.assign(seeds.begin(), seeds.end());
  e.summary.areaOpening = s.get<double>("Area Opening");
  if (e.seeds.empty()) throw input::InputError(root + "/Seeds", "[]", "at least one grain seed");
  spec.measuredFile = s.get<std::string>("Measured File");
  const auto parameters = s.get<Teuchos::Array<std::string>>("Parameters");
  for (const std::string& p : parameters) {
    if (std::find(identifiableParameters().begin(), identifiableParameters().end(), p) == identifiableParameters().end())
      throw input::InputError(root + "/Parameters", "'" + p + "'", "Material keys of: Tensile Strength, Tensile Fracture Energy, Matrix Modulus, Alpha");
    if (std::find(spec.parameters.begin(), spec.parameters.end(), p) != spec.parameters.end())
      throw input::InputError(root + "/Parameters", "'" + p + "'", "each parameter at most once");
    spec.parameters.push_back(p);
  }
  spec.boundsFactor = s.get<double>("Bounds Factor");
  const std::string optimizer = s.get<std::string>("Optimizer");
  spec.optimizer = static_cast<Optimizer>(std::find(kOptimizerNames.begin(), kOptimizerNames.end(), optimizer) - kOptimizerNames.begin());
  spec.relativeTolerance = s.get<double>("Relative Tolerance");
  spec.maximumEvaluations = s.get<int>("Maximum Evaluations");
  spec.outputFile = s.get<std::string>("Output File");
  return spec;
}

}  // namespace mesofrac::identify
