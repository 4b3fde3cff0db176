#include "mesofrac/run/mesh_parameters.hpp"

#include <limits>
#include <sstream>
#include <stdexcept>

#include "mesofrac/coupling/choice_names.hpp"
#include "mesofrac/input/input_error.hpp"

namespace mesofrac::run {

namespace {
using input::Schema;
constexpr double kInf = std::numeric_limits<double>::infinity();

using input::numberText;
}  // namespace

void declareMeshParameters(Schema& schema) {
  const core::Specimen sd;          // the defaults
  const core::PlacementOptions pd;
  Teuchos::ParameterList& sp = schema.root().sublist("Specimen", false, "The specimen (beam frame, m)");
  Schema::declare(sp, "Type", coupling::choiceName(coupling::kSpecimenTypeNames, sd.kind),
                  "'Three-Point Bend Beam' (supports at x = +-S/2, load at x = 0) or 'Prism' (all discrete)",
                  input::oneOf(coupling::choiceNames(coupling::kSpecimenTypeNames)));
  Schema::declare(sp, "Depth", sd.depth, "beam depth D (prism: height along y), m", input::positiveReal());
  Schema::declare(sp, "Thickness", sd.thickness, "thickness b along z, m", input::positiveReal());
  Schema::declare(sp, "Span", sd.span, "support span S (beam; Hoover series: 2.176 D), m", input::positiveReal());
  Schema::declare(sp, "Overhang", sd.overhang, "length beyond each support (beam), m", input::anyReal());
  Schema::declare(sp, "Length", sd.length, "length along x (prism), m", input::positiveReal());
  Schema::declare(sp, "Notch Depth", sd.notchDepth, "notch depth a0 (beam; 0: no notch), m", input::anyReal());
  Schema::declare(sp, "Notch Width", sd.notchWidth, "notch width w_n (beam; 0 allowed: a zero-width notch), m", input::anyReal());
  Schema::declare(sp, "Band Width", sd.bandWidth, "width w of the discrete band |x| <= w/2 (beam); the rest is finite elements, m",
                  input::positiveReal());
  schema.require("Specimen/Depth", "mesh");
  schema.require("Specimen/Depth", "calibrate");

  Teuchos::ParameterList& ms = schema.root().sublist("Meso-Structure", false, "Grains and nodes of the discrete model");
  Schema::declare(ms, "Minimum Grain Diameter", pd.dMin, "d_min: smaller aggregate is matrix (EVSB 2015: 2 mm), m",
                  input::positiveReal());
  Schema::declare(ms, "Maximum Grain Diameter", pd.dMax, "d_max (EVSB 2015: 10 mm), m", input::positiveReal());
  Schema::declare(ms, "Fuller Exponent", pd.fullerExponent, "n of the Fuller curve (d/d_max)^n", input::realInRange(0, false, 3, false));
  Schema::declare(ms, "Aggregate Volume Fraction", pd.aggregateFraction,
                  "aggregate volume fraction v_a of all sizes; the modelled grains fill v_a (1 - (d_min/d_max)^n)",
                  input::realInRange(0, false, 1, false));
  Schema::declare(ms, "Gap", pd.gap, "grain centres are farther apart than (1 + gap)(r_i + r_j)", input::realInRange(0, true, 1, true));
  Schema::declare(ms, "Placement Attempts", pd.attemptsPerGrain, "random positions tried per grain before placement counts as jammed",
                  input::integerInRange(1, 100000000));
  Schema::declare(ms, "Node Spacing", pd.nodeSpacing, "minimum distance between zero-radius surface nodes, m", input::positiveReal());
  Schema::declare(ms, "Node Clearance", pd.nodeClearance, "grains keep r + clearance * d_min from every node",
                  input::realInRange(0, true, 10, true));
  Schema::declare(ms, "Interface Node Spacing", pd.interfaceSpacing,
                  "target spacing of the finite-element nodes on the band's interface planes, m",
                  input::positiveReal());
  Schema::declare(ms, "Interface Subdivision", pd.interfaceSubdivision,
                  "auxiliary particles per FE element edge on the interface planes; those between FE nodes follow the "
                  "FE face (hanging nodes). 0: automatic, the largest number that keeps them Node Spacing apart (2 for "
                  "5 mm FE faces and 2 mm nodes; 1 with Interface Rotations: Free). With 1 (particles at the FE nodes "
                  "only) small grains reach the plane between them uncoupled, a weak plane (doc/validation.md)",
                  input::integerInRange(0, 8));
  Schema::declare(ms, "Placement Band Width", pd.placementBandWidth,
                  "beams: > Band Width places the grains and surface nodes as in a band this wide (the same seed, the "
                  "same random draws) and keeps those inside Band Width, clear of its interface planes, so that a lean "
                  "model and the full one share the meso-structure (doc/validation.md); 0: the band itself, m",
                  input::realInRange(0, true, kInf, false));
  Schema::declare(ms, "Seed", static_cast<int>(pd.seed), "seed of the grain and node placement", input::integerInRange(0, std::numeric_limits<int>::max()));
}

MeshJob meshJobFromParameters(const Teuchos::ParameterList& p) {
  MeshJob job;
  const std::string root = p.name();
  const auto& sp = p.sublist("Specimen");
  core::Specimen& s = job.specimen;
  s.kind = coupling::choiceValue(coupling::kSpecimenTypeNames, sp.get<std::string>("Type"));
  s.depth = sp.get<double>("Depth");
  s.thickness = sp.get<double>("Thickness");
  s.span = sp.get<double>("Span");
  s.overhang = sp.get<double>("Overhang");
  s.length = sp.get<double>("Length");
  s.notchDepth = sp.get<double>("Notch Depth");
  s.notchWidth = sp.get<double>("Notch Width");
  s.bandWidth = sp.get<double>("Band Width");
  // core names the offending quantity first ("notch depth = ..."): map it to its key.
  const std::pair<const char*, const char*> keys[] = {
      {"notch depth", "Specimen/Notch Depth"}, {"notch width", "Specimen/Notch Width"}, {"band width", "Specimen/Band Width"},
      {"overhang", "Specimen/Overhang"},       {"span", "Specimen/Span"},               {"depth", "Specimen/Depth"},
      {"thickness", "Specimen/Thickness"},     {"length", "Specimen/Length"}};
  try {
    core::validateSpecimen(s);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    for (const auto& [name, key] : keys)
      if (what.rfind(name, 0) == 0) {
        const auto colon = what.find(": ");
        const auto eq = what.find(" = ");
        throw input::InputError(root + "/" + key, what.substr(eq + 3, colon - eq - 3), what.substr(colon + 2));
      }
    throw input::InputError(root + "/Specimen", "these sizes", what);
  }

  const auto& ms = p.sublist("Meso-Structure");
  core::PlacementOptions& o = job.placement;
  o.dMin = ms.get<double>("Minimum Grain Diameter");
  o.dMax = ms.get<double>("Maximum Grain Diameter");
  o.fullerExponent = ms.get<double>("Fuller Exponent");
  o.aggregateFraction = ms.get<double>("Aggregate Volume Fraction");
  o.gap = ms.get<double>("Gap");
  o.attemptsPerGrain = ms.get<int>("Placement Attempts");
  o.nodeSpacing = ms.get<double>("Node Spacing");
  o.nodeClearance = ms.get<double>("Node Clearance");
  o.interfaceSpacing = ms.get<double>("Interface Node Spacing");
  o.interfaceSubdivision = ms.get<int>("Interface Subdivision");
  o.seed = static_cast<std::uint64_t>(ms.get<int>("Seed"));
  o.placementBandWidth = ms.get<double>("Placement Band Width");
  const std::string msRoot = root + "/Meso-Structure/";
  if (!(o.dMin < o.dMax))
    throw input::InputError(msRoot + "Minimum Grain Diameter", numberText(o.dMin),
                            "must be smaller than Maximum Grain Diameter = " + numberText(o.dMax));
  try {
    core::validatePlacement(s, o);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.rfind("placement band", 0) == 0 ? "Placement Band Width"
                            : what.rfind("aggregate", 0) == 0  ? "Aggregate Volume Fraction"
                            : what.rfind("maximum", 0) == 0  ? "Maximum Grain Diameter"
                            : what.rfind("minimum", 0) == 0  ? "Minimum Grain Diameter"
                            : what.rfind("gap", 0) == 0      ? "Gap"
                            : what.rfind("node", 0) == 0     ? "Node Spacing"
                            : what.rfind("interface", 0) == 0 ? "Interface Node Spacing"
                                                              : "Placement Attempts";
    throw input::InputError(msRoot + key, input::entryText(ms.getEntry(key)), what);
  }
  job.output = outputFromParameters(p);
  return job;
}

}  // namespace mesofrac::run
