#include "mesofrac/study/study_parameters.hpp"

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::study {

namespace {
using input::Schema;

std::vector<std::string> strings(const Teuchos::ParameterList& list, const std::string& key) {
  const auto a = list.get<Teuchos::Array<std::string>>(key);
  return {a.begin(), a.end()};
}
}  // namespace

void declareStudyParameters(Schema& schema) {
  const StudySpec d;
  Teuchos::ParameterList& s = schema.root().sublist("Study", false, "An ensemble of fracture runs (`mesofrac study`)");
  Schema::declare(s, "Base Input", std::string("none"),
                  "study: the run input (Job: run) of the notched Hoover geometries (needed when Geometries names one); each "
                  "item replaces its Specimen, Meso-Structure/Seed, Random Field/Library File and Realization, and Output/File",
                  input::nonEmptyString());
  Schema::declare(s, "Shallow Base Input", std::string("same"),
                  "study: the run input of the Hoover beams without a notch or with a shallow one (a0/D at most Shallow Notch "
                  "Ratio; e.g. gauge control, as the crack need not start at the notch); 'same': Base Input",
                  input::nonEmptyString());
  Schema::declare(s, "Shallow Notch Ratio", d.shallowNotchRatio,
                  "study: Hoover beams with a0/D at most this take Shallow Base Input (0.075: notches c, d and e)",
                  input::realInRange(0, true, 1, false));
  Schema::declare(s, "Geometries", Teuchos::Array<std::string>(1, "Da"),
                  "study: Hoover beam names (size A-D, notch a-e: Da, Dc, Dd, De, Ca ... Ae; EVSB 2015) or run input files "
                  "(NAME.yaml: that input is the run, its own Specimen kept)",
                  input::stringArray(true));
  Schema::declare(s, "Seeds", Teuchos::Array<int>(), "study: grain seeds of the deterministic runs (H = 1), one run per seed and geometry",
                  input::integerArray(-1, 0, 2147483647));
  Teuchos::ParameterList& f = s.sublist("Random Fields", false, "The stochastic runs");
  Schema::declare(f, "Libraries", Teuchos::Array<std::string>(),
                  "study: result files of `mesofrac field` (e.g. one per correlation length); each geometry is run with every "
                  "realization of each",
                  input::stringArray(false));
  Schema::declare(f, "Field Inputs", Teuchos::Array<std::string>(),
                  "study: field inputs (Job: field, e.g. one per correlation length) whose libraries the study builds once, as "
                  "DIRECTORY/fields/NAME.h5, and uses after Libraries",
                  input::stringArray(false));
  Schema::declare(f, "Realizations", d.realizations, "study: realizations 0 .. n-1 of each library are run (EVSB 2015: 24)",
                  input::integerInRange(0, 1000000));
  Schema::declare(f, "First Seed", d.firstStochasticSeed,
                  "study: realization i is run with grain seed First Seed + i (the same grains for every library)",
                  input::integerInRange(0, 2147483647));
  Schema::declare(s, "Directory", d.directory,
                  "study: where the items' summaries and checkpoints (DIRECTORY/items), study.h5 and summaries.csv go",
                  input::nonEmptyString());
  Schema::declare(s, "Ranks Per Run", d.ranksPerRun,
                  "study: MPI ranks of each run; the world is split into groups of this many, each taking the next item (largest first) when it is free",
                  input::integerInRange(1, 1000000));
  Schema::declare(s, "Keep Result Files", d.keepResultFiles,
                  "study: keep each run's result file (DIRECTORY/items/NAME.h5 and .xdmf) next to its summary", input::boolean());
  Schema::declare(s, "Profile Bin Height", d.summary.profileBinHeight, "study: height of the strips of the dissipation profile g(y), upwards from the notch tip, m (EVSB 2015: 2 tau = 10 mm)",
                  input::positiveReal());
  Schema::declare(s, "Area Opening", d.summary.areaOpening,
                  "study: the area under load-opening (CMOD, or the largest gauge under gauge control) is taken up to this opening, m "
                  "(EVSB 2015: 0.15 mm)",
                  input::positiveReal());
  Schema::declare(s, "Crack Band Half Width", d.summary.crackBandHalfWidth,
                  "study: energy within this distance along x of the macro-crack counts as inside it, m (EVSB 2015: 15 mm)",
                  input::positiveReal());
  Schema::declare(s, "Bottom Height", d.summary.bottomHeight,
                  "study: the inside/outside energies are those of the contacts below this height, m (EVSB 2015: 20 mm)",
                  input::positiveReal());
  schema.require("Study/Geometries", "study");
}

StudySpec studySpecFromParameters(const Teuchos::ParameterList& effective) {
  const std::string root = effective.name() + "/Study";
  const Teuchos::ParameterList& s = effective.sublist("Study");
  StudySpec spec;
  spec.baseInput = s.get<std::string>("Base Input");
  const std::string shallow = s.get<std::string>("Shallow Base Input");
  spec.shallowBaseInput = shallow == "same" ? spec.baseInput : shallow;
  spec.shallowNotchRatio = s.get<double>("Shallow Notch Ratio");
  spec.geometries = strings(s, "Geometries");
  const auto seeds = s.get<Teuchos::Array<int>>("Seeds");
  spec.seeds.assign(seeds.begin(), seeds.end());
  const Teuchos::ParameterList& f = s.sublist("Random Fields");
  spec.libraries = strings(f, "Libraries");
  spec.fieldInputs = strings(f, "Field Inputs");
  spec.realizations = f.get<int>("Realizations");
  spec.firstStochasticSeed = f.get<int>("First Seed");
  spec.directory = s.get<std::string>("Directory");
  spec.ranksPerRun = s.get<int>("Ranks Per Run");
  spec.keepResultFiles = s.get<bool>("Keep Result Files");
  spec.summary.profileBinHeight = s.get<double>("Profile Bin Height");
  spec.summary.areaOpening = s.get<double>("Area Opening");
  spec.summary.crackBandHalfWidth = s.get<double>("Crack Band Half Width");
  spec.summary.bottomHeight = s.get<double>("Bottom Height");
  const bool fields = !spec.libraries.empty() || !spec.fieldInputs.empty();
  if (spec.realizations > 0 && !fields)
    throw input::InputError(root + "/Random Fields/Realizations", std::to_string(spec.realizations),
                            "stochastic runs need at least one library (Random Fields/Libraries or Field Inputs)");
  if (fields && spec.realizations == 0)
    throw input::InputError(root + "/Random Fields/Realizations", "0",
                            "> 0 to run the libraries given (or leave Libraries and Field Inputs out)");
  if (spec.seeds.empty() && spec.realizations == 0)
    throw input::InputError(root + "/Seeds", "[]", "a study needs runs: grain seeds, or Random Fields with Realizations > 0");
  for (std::size_t i = 0; i < spec.seeds.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.seeds[i] == spec.seeds[j])
        throw input::InputError(root + "/Seeds", std::to_string(spec.seeds[i]), "each seed at most once");
  for (std::size_t i = 0; i < spec.geometries.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (spec.geometries[i] == spec.geometries[j])
        throw input::InputError(root + "/Geometries", "'" + spec.geometries[i] + "'", "each geometry at most once");
  return spec;
}

}  // namespace mesofrac::study
