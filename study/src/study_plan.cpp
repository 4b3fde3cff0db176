#include "mesofrac/study/study_plan.hpp"

#include <fstream>
#include <map>
#include <stdexcept>

#include "mesofrac/core/specimen.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/regular_file.hpp"
#include "mesofrac/run/field_library_file.hpp"
#include "mesofrac/run/fracture_run.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "mesofrac/stochastic/field_library.hpp"
#include "mesofrac/study/root_input.hpp"

namespace mesofrac::study {

namespace {

const char* kRoot = "mesofrac/Study";

bool isRoot(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank == 0;
}

// Rank 0's text on every rank; a text starting with '!' is an error message.
std::string broadcast(std::string text, MPI_Comm comm) {
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  return text;
}

void throwIfError(const std::string& text) {
  if (!text.empty() && text[0] == '!') throw input::InputError::verbatim(text.substr(1));
}

bool isInputFile(const std::string& geometry) {
  return geometry.size() > 5 && geometry.compare(geometry.size() - 5, 5, ".yaml") == 0;
}

std::string stem(const std::string& path) {
  const auto slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos ? name : name.substr(0, dot);
}

// The realization count of a field library (rank 0 reads).
int realizationsOf(const std::string& file, const std::string& keyPath, MPI_Comm comm) {
  std::string text;
  if (isRoot(comm)) {
    try {
      const std::string problem = io::regularFileProblem(file);
      if (!problem.empty()) throw std::runtime_error(problem);
      const io::Hdf5File h5(file, io::Hdf5File::Mode::ReadOnly);
      run::requireFieldLibrary(h5);
      text = std::to_string(stochastic::FieldLibrary::load(h5, "/field").realizationCount());
    } catch (const std::exception& e) {
      text = "!" + std::string(input::InputError(keyPath, "'" + file + "'",
                                                 std::string("not a readable field result of `mesofrac field` (") + e.what() + ")")
                                   .what());
    }
  }
  text = broadcast(text, comm);
  throwIfError(text);
  return std::stoi(text);
}

// The geometry's specimen replaces the base input's.
void setSpecimen(Teuchos::ParameterList& user, const core::Specimen& s) {
  Teuchos::ParameterList& sp = user.sublist("Specimen");
  sp.set("Type", std::string("Three-Point Bend Beam"));
  sp.set("Depth", s.depth);
  sp.set("Thickness", s.thickness);
  sp.set("Span", s.span);
  sp.set("Overhang", s.overhang);
  sp.set("Notch Depth", s.notchDepth);
  sp.set("Notch Width", s.notchWidth);
  sp.set("Band Width", s.bandWidth);
}

// A geometry: its run input (user form, before the item's changes) and the text it came from.
struct Geometry {
  std::string label;  // item names start with it
  Teuchos::ParameterList user;
  std::string source;  // the key path and file it came from, for messages
};

class GeometryReader {
 public:
  GeometryReader(const StudySpec& spec, MPI_Comm comm) : spec_(spec), comm_(comm) {}

  Geometry read(const std::string& name, std::size_t position) {
    const std::string key = std::string(kRoot) + "/Geometries[" + std::to_string(position) + "]";
    if (isInputFile(name)) {
      Geometry g{stem(name), parse(readInputText(name, key, comm_), name), name};
      return g;
    }
    core::Specimen specimen;
    try {
      specimen = core::hooverBeam(name);
    } catch (const std::invalid_argument&) {
      throw input::InputError(key, "'" + name + "'",
                              "a Hoover beam name (a size letter A-D and a notch letter a-e: Da, De, Ca ... Ae) or a run input "
                              "file NAME.yaml");
    }
    const bool deep = specimen.notchDepth > spec_.shallowNotchRatio * specimen.depth * (1 + 1e-9);
    const std::string& file = deep ? spec_.baseInput : spec_.shallowBaseInput;
    if (file == "none")
      throw input::InputError(std::string(kRoot) + (deep ? "/Base Input" : "/Shallow Base Input"), "'none'",
                              "a run input file (Job: run): Geometries[" + std::to_string(position) + "] '" + name +
                                  "' is a Hoover beam and takes everything but its Specimen from it");
    Geometry g{name, base(file, deep ? "Base Input" : "Shallow Base Input"), file};
    setSpecimen(g.user, specimen);
    return g;
  }

 private:
  Teuchos::ParameterList base(const std::string& file, const std::string& key) {
    auto it = bases_.find(file);
    if (it == bases_.end()) it = bases_.emplace(file, parse(readInputText(file, std::string(kRoot) + "/" + key, comm_), file)).first;
    return it->second;
  }
  static Teuchos::ParameterList parse(const std::string& text, const std::string& file) {
    Teuchos::ParameterList user = input::parseYaml(text, file);
    if (!user.isParameter("Job") || !user.isType<std::string>("Job") || user.get<std::string>("Job") != "run")
      throw input::InputError(file + ": mesofrac/Job", user.isParameter("Job") ? input::entryText(user.getEntry("Job")) : "missing",
                              "a study's base inputs and geometry files are run inputs (Job: run)");
    return user;
  }

  const StudySpec& spec_;
  MPI_Comm comm_;
  std::map<std::string, Teuchos::ParameterList> bases_;
};

// The item's run input: the geometry's with its seed, field and files; validated with every rule.
Teuchos::ParameterList itemInput(const StudySpec& spec, const std::vector<std::string>& libraries, const StudyItem& item,
                                 const Geometry& g) {
  Teuchos::ParameterList user = g.user;
  user.sublist("Meso-Structure").set("Seed", item.seed);
  Teuchos::ParameterList& field = user.sublist("Random Field");
  field.set("Library File", item.library >= 0 ? libraries[static_cast<std::size_t>(item.library)] : std::string("none"));
  field.set("Realization", item.library >= 0 ? item.realization : 0);
  Teuchos::ParameterList& out = user.sublist("Output");
  out.set("File", resultFileName(spec, item));
  out.set("Plot", false);
  out.set("Peak State", true);
  try {
    Teuchos::ParameterList effective = run::validateRunInput(user);
    run::runInputFromParameters(effective);  // the rules between keys
    return effective;
  } catch (const input::InputError& e) {
    throw input::InputError("study item " + item.name + " (from " + g.source + "): " + e.detail());
  }
}

double bandVolume(const Teuchos::ParameterList& effective) {
  const Teuchos::ParameterList& s = effective.sublist("Specimen");
  return s.get<double>("Band Width") * s.get<double>("Depth") * s.get<double>("Thickness");
}

}  // namespace

StudyPlan planStudy(const StudySpec& spec, MPI_Comm comm) {
  StudyPlan plan;
  std::vector<std::string> libraries = spec.libraries;  // the given ones, then those the study builds
  auto requireRealizations = [&](const std::string& file, int available) {
    if (spec.realizations > available)
      throw input::InputError(std::string(kRoot) + "/Random Fields/Realizations", std::to_string(spec.realizations),
                              "the library '" + file + "' holds " + std::to_string(available) + " realizations");
  };
  for (std::size_t l = 0; l < spec.libraries.size(); ++l) {
    const std::string key = std::string(kRoot) + "/Random Fields/Libraries[" + std::to_string(l) + "]";
    requireRealizations(spec.libraries[l], realizationsOf(spec.libraries[l], key, comm));
    plan.libraryLabels.push_back(stem(spec.libraries[l]));
  }
  for (std::size_t f = 0; f < spec.fieldInputs.size(); ++f) {
    const std::string& file = spec.fieldInputs[f];
    const std::string key = std::string(kRoot) + "/Random Fields/Field Inputs[" + std::to_string(f) + "]";
    PlannedField field;
    field.file = spec.directory + "/fields/" + stem(file) + ".h5";
    try {
      field.input = run::fieldSchema().validate(input::parseYaml(readInputText(file, key, comm), file));
      const run::FieldJob job = run::fieldJobFromParameters(field.input);
      requireRealizations(file, job.library.realizations);
    } catch (const input::InputError& e) {
      if (e.path() == std::string(kRoot) + "/Random Fields/Realizations" || e.path() == key) throw;
      throw input::InputError(key + " '" + file + "': " + e.detail());
    }
    for (const std::string& label : plan.libraryLabels)
      if (label == stem(file)) throw input::InputError(key, "'" + file + "'", "a library name not used before ('" + label + "')");
    plan.libraryLabels.push_back(stem(file));
    libraries.push_back(field.file);
    plan.fields.push_back(std::move(field));
  }
  GeometryReader reader(spec, comm);
  std::vector<Geometry> geometries;
  for (std::size_t g = 0; g < spec.geometries.size(); ++g) geometries.push_back(reader.read(spec.geometries[g], g));
  for (std::size_t g = 0; g < geometries.size(); ++g)
    for (std::size_t h = 0; h < g; ++h)
      if (geometries[g].label == geometries[h].label)
        throw input::InputError(std::string(kRoot) + "/Geometries[" + std::to_string(g) + "]", "'" + spec.geometries[g] + "'",
                                "names another geometry's '" + geometries[h].label + "' (item names must differ)");

  auto add = [&](const Geometry& g, const std::string& geometry, int seed, int library, int realization) {
    StudyItem item;
    item.index = plan.items.size();
    item.geometry = geometry;
    item.seed = seed;
    item.library = library;
    item.realization = realization;
    item.name = g.label + (library < 0 ? "_s" + std::to_string(seed)
                                       : "_f" + std::to_string(library) + "_r" + std::to_string(realization));
    item.input = itemInput(spec, libraries, item, g);
    item.cost = bandVolume(item.input);
    plan.items.push_back(std::move(item));
  };
  // Seed by seed (realization by realization), so that a study stopped part-way holds as many runs of
  // every geometry.
  for (int seed : spec.seeds)
    for (std::size_t g = 0; g < geometries.size(); ++g) add(geometries[g], spec.geometries[g], seed, -1, -1);
  for (int r = 0; r < spec.realizations; ++r)
    for (std::size_t l = 0; l < libraries.size(); ++l)
      for (std::size_t g = 0; g < geometries.size(); ++g)
        add(geometries[g], spec.geometries[g], spec.firstStochasticSeed + r, static_cast<int>(l), r);
  return plan;
}

std::string summaryFileName(const StudySpec& spec, const StudyItem& item) {
  return spec.directory + "/items/" + item.name + ".summary.h5";
}

std::string resultFileName(const StudySpec& spec, const StudyItem& item) { return spec.directory + "/items/" + item.name + ".h5"; }

std::vector<std::size_t> itemsByCost(const StudyPlan& plan) {
  std::vector<std::size_t> order(plan.items.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return plan.items[a].cost > plan.items[b].cost; });
  return order;
}

}  // namespace mesofrac::study
