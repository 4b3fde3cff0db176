// One source of defaults: the run schema's defaults, translated, equal default-constructed
// coupling::FractureRunSettings key by key; every key of the run's sections is covered; and a rule
// that ties two settings together refuses the bad combination through the library as it does
// through the command line (tests/fail: run_tangent_with_cholesky).
#include <gtest/gtest.h>
#include <mpi.h>

#include <set>
#include <string>

#include "mesofrac/coupling/fracture_analysis.hpp"
#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/run/fracture_run.hpp"
#include "mesofrac/run/run_parameters.hpp"

using namespace mesofrac;

namespace {

// A run input with only its required key (and a notch, so the default CMOD control is allowed).
Teuchos::ParameterList minimalInput(const std::string& extra = "") {
  return run::validateRunInput(input::parseYaml("mesofrac:\n  Job: run\n  Specimen:\n    Depth: 0.093\n    Notch Depth: 0.0279\n" + extra,
                                                "minimal.yaml"));
}

// The tiny notched beam with coarse grains and one step: if a rule failed to refuse it, the run
// would end in seconds (and the test fail) instead of running a beam of default grains for minutes.
const char* kTinyBeam =
    "mesofrac:\n  Job: run\n  Specimen:\n    Depth: 0.04\n    Span: 0.08704\n    Overhang: 0.00448\n"
    "    Notch Depth: 0.012\n    Band Width: 0.02\n  Meso-Structure:\n    Minimum Grain Diameter: 0.006\n"
    "    Maximum Grain Diameter: 0.010\n    Node Spacing: 0.006\n    Interface Node Spacing: 0.008\n    Seed: 4\n"
    "  Finite Elements:\n    Element Size: 0.008\n  Loading:\n    Maximum Steps: 1\n  Output:\n    Checkpoint Interval: 0\n";

// Every leaf key path of a list ("Solver/Tolerance").
void collectKeys(const Teuchos::ParameterList& list, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = list.begin(); it != list.end(); ++it) {
    const std::string name = list.name(it);
    if (list.entry(it).isList()) collectKeys(list.sublist(name), prefix + name + "/", out);
    else out.insert(prefix + name);
  }
}

}  // namespace

TEST(RunDefaults, SchemaDefaultsEqualDefaultConstructedSettingsKeyByKey) {
  const run::RunInput in = run::runInputFromParameters(minimalInput());
  const coupling::FractureRunSettings& s = in.settings;
  coupling::FractureRunSettings d;
  d.specimen.depth = 0.093;
  d.specimen.notchDepth = 0.0279;
  // Specimen, Meso-Structure
  EXPECT_EQ(s.specimen.kind, d.specimen.kind) << "Specimen/Type";
  EXPECT_EQ(s.specimen.thickness, d.specimen.thickness) << "Specimen/Thickness";
  EXPECT_EQ(s.specimen.span, d.specimen.span) << "Specimen/Span";
  EXPECT_EQ(s.specimen.overhang, d.specimen.overhang) << "Specimen/Overhang";
  EXPECT_EQ(s.specimen.length, d.specimen.length) << "Specimen/Length";
  EXPECT_EQ(s.specimen.notchWidth, d.specimen.notchWidth) << "Specimen/Notch Width";
  EXPECT_EQ(s.specimen.bandWidth, d.specimen.bandWidth) << "Specimen/Band Width";
  const auto &p = s.mesoStructure, &pd = d.mesoStructure;
  EXPECT_EQ(p.dMin, pd.dMin) << "Meso-Structure/Minimum Grain Diameter";
  EXPECT_EQ(p.dMax, pd.dMax) << "Meso-Structure/Maximum Grain Diameter";
  EXPECT_EQ(p.fullerExponent, pd.fullerExponent) << "Meso-Structure/Fuller Exponent";
  EXPECT_EQ(p.aggregateFraction, pd.aggregateFraction) << "Meso-Structure/Aggregate Volume Fraction";
  EXPECT_EQ(p.gap, pd.gap) << "Meso-Structure/Gap";
  EXPECT_EQ(p.attemptsPerGrain, pd.attemptsPerGrain) << "Meso-Structure/Placement Attempts";
  EXPECT_EQ(p.nodeSpacing, pd.nodeSpacing) << "Meso-Structure/Node Spacing";
  EXPECT_EQ(p.nodeClearance, pd.nodeClearance) << "Meso-Structure/Node Clearance";
  EXPECT_EQ(p.interfaceSpacing, pd.interfaceSpacing) << "Meso-Structure/Interface Node Spacing";
  EXPECT_EQ(p.interfaceSubdivision, pd.interfaceSubdivision) << "Meso-Structure/Interface Subdivision";
  EXPECT_EQ(p.seed, pd.seed) << "Meso-Structure/Seed";
  EXPECT_EQ(p.placementBandWidth, pd.placementBandWidth) << "Meso-Structure/Placement Band Width";
  // Material
  const auto &m = s.material, &md = d.material;
  EXPECT_EQ(m.matrixModulus, md.matrixModulus) << "Material/Matrix Modulus";
  EXPECT_EQ(m.aggregateToMatrixRatio, md.aggregateToMatrixRatio) << "Material/Aggregate To Matrix Modulus Ratio";
  EXPECT_EQ(m.alpha, md.alpha) << "Material/Alpha";
  EXPECT_EQ(m.tensileStrength, md.tensileStrength) << "Material/Tensile Strength";
  EXPECT_EQ(m.tensileFractureEnergy, md.tensileFractureEnergy) << "Material/Tensile Fracture Energy";
  EXPECT_EQ(m.shearStrengthRatio, md.shearStrengthRatio) << "Material/Shear Strength Ratio";
  EXPECT_EQ(m.shearEnergyRatio, md.shearEnergyRatio) << "Material/Shear Energy Ratio";
  EXPECT_EQ(m.compressiveStrengthRatio, md.compressiveStrengthRatio) << "Material/Compressive Strength Ratio";
  EXPECT_EQ(m.compressiveHardeningRatio, md.compressiveHardeningRatio) << "Material/Compressive Hardening Ratio";
  EXPECT_EQ(m.density, md.density) << "Material/Density";
  // Random Field
  EXPECT_TRUE(in.field.libraryFile.empty()) << "Random Field/Library File";
  EXPECT_EQ(in.field.realization, run::FacetFieldSpec{}.realization) << "Random Field/Realization";
  EXPECT_EQ(in.field.offset, run::FacetFieldSpec{}.offset) << "Random Field/Offset";
  EXPECT_EQ(in.field.normalizeVariance, run::FacetFieldSpec{}.normalizeVariance) << "Random Field/Normalize Variance";
  EXPECT_FALSE(s.contactMultipliers) << "no field: H = 1";
  // Finite Elements
  const auto &f = s.finiteElements, &fd = d.finiteElements;
  EXPECT_EQ(f.youngModulus, fd.youngModulus) << "Finite Elements/Young Modulus";
  EXPECT_EQ(f.poissonRatio, fd.poissonRatio) << "Finite Elements/Poisson Ratio";
  EXPECT_EQ(f.elementSize, fd.elementSize) << "Finite Elements/Element Size";
  EXPECT_EQ(f.gradingRatio, fd.gradingRatio) << "Finite Elements/Grading Ratio";
  EXPECT_EQ(f.maximumElementSize, fd.maximumElementSize) << "Finite Elements/Maximum Element Size";
  EXPECT_EQ(f.incompatibleModes, fd.incompatibleModes) << "Finite Elements/Incompatible Modes";
  EXPECT_EQ(f.interfaceRotations, fd.interfaceRotations) << "Finite Elements/Interface Rotations";
  EXPECT_EQ(f.interfaceContacts, fd.interfaceContacts) << "Finite Elements/Interface Contacts";
  // Loading
  const auto &l = s.loading, &ld = d.loading;
  EXPECT_EQ(l.control, ld.control) << "Loading/Control";
  EXPECT_EQ(l.selfWeight, ld.selfWeight) << "Loading/Self-Weight";
  EXPECT_EQ(l.plateWidth, ld.plateWidth) << "Loading/Plate Width";
  EXPECT_EQ(l.cmodGaugeLength, ld.cmodGaugeLength) << "Loading/CMOD Gauge Length";
  EXPECT_EQ(l.gaugeLength, ld.gaugeLength) << "Loading/Gauge Length";
  EXPECT_EQ(l.gaugeCount, ld.gaugeCount) << "Loading/Gauge Count";
  EXPECT_EQ(l.initialIncrement, ld.initialIncrement) << "Loading/Initial Increment";
  EXPECT_EQ(l.minimumIncrement, ld.minimumIncrement) << "Loading/Minimum Increment";
  EXPECT_EQ(l.maximumIncrement, ld.maximumIncrement) << "Loading/Maximum Increment";
  EXPECT_EQ(l.fastIterations, ld.fastIterations) << "Loading/Fast Iterations";
  EXPECT_EQ(l.damageIncrementTarget, ld.damageIncrementTarget) << "Loading/Damage Increment Target";
  EXPECT_EQ(l.dissipationControl, ld.dissipationControl) << "Loading/Dissipation Control";
  EXPECT_EQ(l.controlFallback, ld.controlFallback) << "Loading/Control Fallback";
  EXPECT_EQ(l.stopFraction, ld.stopFraction) << "Loading/Stop Fraction";
  EXPECT_EQ(l.maximumControl, ld.maximumControl) << "Loading/Maximum Control";
  EXPECT_EQ(l.maximumSteps, ld.maximumSteps) << "Loading/Maximum Steps";
  // Solver
  const auto &ls = s.solver.linear, &lsd = d.solver.linear;
  const auto &ps = s.solver.path, &psd = d.solver.path;
  EXPECT_EQ(ps.energyReleaseLoadChange, psd.energyReleaseLoadChange) << "Loading/Energy Release Load Change";
  EXPECT_EQ(ps.energyReleaseSecantRatio, psd.energyReleaseSecantRatio) << "Loading/Energy Release Secant Ratio";
  EXPECT_EQ(ls.choice, lsd.choice) << "Solver/Linear Solver";
  EXPECT_EQ(ls.factorReuse, lsd.factorReuse) << "Solver/Factor Reuse";
  EXPECT_EQ(ls.factorizationCost, lsd.factorizationCost) << "Solver/Factorization Cost";
  EXPECT_EQ(ls.factorPrecision, lsd.factorPrecision) << "Solver/Factor Precision";
  EXPECT_EQ(ls.borderedSolve, lsd.borderedSolve) << "Solver/Bordered Solve";
  EXPECT_EQ(ls.reuseFactors, lsd.reuseFactors) << "Solver/Reuse Factors";
  EXPECT_EQ(ls.tolerance, lsd.tolerance) << "Solver/Linear Tolerance";
  EXPECT_EQ(ls.maxIterations, lsd.maxIterations) << "Solver/Linear Maximum Iterations";
  EXPECT_EQ(ls.verbose, lsd.verbose) << "Solver/Verbose (linear)";
  EXPECT_EQ(ps.linearForcing, psd.linearForcing) << "Solver/Linear Forcing";
  EXPECT_EQ(ps.tolerance, psd.tolerance) << "Solver/Tolerance";
  EXPECT_EQ(s.solver.balanceReference, d.solver.balanceReference) << "Solver/Out-of-Balance Reference";
  EXPECT_EQ(s.solver.acceptDamageAtMinimum, d.solver.acceptDamageAtMinimum) << "Solver/Accept Damage At Minimum Increment";
  EXPECT_EQ(s.solver.stallAcceptanceAtMinimum, d.solver.stallAcceptanceAtMinimum) << "Solver/Accept Stall At Minimum Increment";
  EXPECT_EQ(ps.maxIterations, psd.maxIterations) << "Solver/Maximum Iterations";
  EXPECT_EQ(ps.stiffness, psd.stiffness) << "Solver/Stiffness";
  EXPECT_EQ(ps.tangentIterations, psd.tangentIterations) << "Solver/Tangent Iterations";
  EXPECT_EQ(ps.tangentCheckIteration, psd.tangentCheckIteration) << "Solver/Tangent Check Iteration";
  EXPECT_EQ(ps.tangentStallIterations, psd.tangentStallIterations) << "Solver/Tangent Stall Iterations";
  EXPECT_EQ(ps.unloadingChecks, psd.unloadingChecks) << "Solver/Unloading Checks";
  EXPECT_EQ(ps.stallRescue, psd.stallRescue) << "Solver/Tangent Stall Rescue";
  EXPECT_EQ(ps.stallAcceptanceFactor, psd.stallAcceptanceFactor) << "Solver/Stall Acceptance Factor";
  EXPECT_EQ(ps.stagnationIterations, psd.stagnationIterations) << "Solver/Stagnation Iterations";
  EXPECT_EQ(ps.lineSearch, psd.lineSearch) << "Solver/Line Search";
  EXPECT_EQ(ps.maxDamageIncrement, psd.maxDamageIncrement) << "Solver/Maximum Damage Increment";
  EXPECT_EQ(ps.verbose, psd.verbose) << "Solver/Verbose";
  // Output
  EXPECT_EQ(s.output.stateInterval, d.output.stateInterval) << "Output/State Interval";
  EXPECT_EQ(s.output.checkpointInterval, d.output.checkpointInterval) << "Output/Checkpoint Interval";
  EXPECT_EQ(s.output.traceCutBacks, d.output.traceCutBacks) << "Output/Trace Cut-Backs";
  EXPECT_EQ(s.output.peakState, d.output.peakState) << "Output/Peak State";
  EXPECT_EQ(in.output.file, run::OutputSpec{}.file) << "Output/File";
  EXPECT_EQ(in.output.plot, run::OutputSpec{}.plot) << "Output/Plot";
  EXPECT_EQ(in.output.plotSliceZ, run::OutputSpec{}.plotSliceZ) << "Output/Plot Slice z";
}

TEST(RunDefaults, EveryKeyOfTheRunSchemaIsComparedAbove) {
  // A key added to the schema must be added to the comparison above (and this list).
  const std::set<std::string> compared = {
      "Job", "Specimen/Type", "Specimen/Depth", "Specimen/Thickness", "Specimen/Span", "Specimen/Overhang", "Specimen/Length",
      "Specimen/Notch Depth", "Specimen/Notch Width", "Specimen/Band Width", "Meso-Structure/Minimum Grain Diameter",
      "Meso-Structure/Maximum Grain Diameter", "Meso-Structure/Fuller Exponent", "Meso-Structure/Aggregate Volume Fraction",
      "Meso-Structure/Gap", "Meso-Structure/Placement Attempts", "Meso-Structure/Node Spacing", "Meso-Structure/Node Clearance",
      "Meso-Structure/Interface Node Spacing", "Meso-Structure/Interface Subdivision", "Meso-Structure/Seed", "Meso-Structure/Placement Band Width", "Material/Matrix Modulus",
      "Material/Aggregate To Matrix Modulus Ratio", "Material/Alpha", "Material/Tensile Strength", "Material/Tensile Fracture Energy",
      "Material/Shear Strength Ratio", "Material/Shear Energy Ratio", "Material/Compressive Strength Ratio",
      "Material/Compressive Hardening Ratio", "Material/Density", "Random Field/Library File", "Random Field/Realization",
      "Random Field/Offset", "Random Field/Normalize Variance", "Finite Elements/Young Modulus", "Finite Elements/Poisson Ratio",
      "Finite Elements/Element Size", "Finite Elements/Grading Ratio", "Finite Elements/Maximum Element Size", "Finite Elements/Incompatible Modes", "Finite Elements/Interface Rotations", "Finite Elements/Interface Contacts", "Loading/Control",
      "Loading/Self-Weight", "Loading/Plate Width", "Loading/CMOD Gauge Length", "Loading/Gauge Length", "Loading/Gauge Count",
      "Loading/Initial Increment", "Loading/Minimum Increment", "Loading/Maximum Increment", "Loading/Fast Iterations",
      "Loading/Damage Increment Target", "Loading/Dissipation Control", "Loading/Control Fallback", "Loading/Energy Release Load Change",
      "Loading/Energy Release Secant Ratio", "Loading/Stop Fraction", "Loading/Maximum Control", "Loading/Maximum Steps",
      "Solver/Linear Solver", "Solver/Factor Reuse", "Solver/Factor Precision", "Solver/Bordered Solve", "Solver/Factorization Cost", "Solver/Reuse Factors", "Solver/Linear Tolerance",
      "Solver/Linear Forcing", "Solver/Linear Maximum Iterations", "Solver/Tolerance", "Solver/Out-of-Balance Reference",
      "Solver/Accept Damage At Minimum Increment", "Solver/Accept Stall At Minimum Increment",
      "Solver/Maximum Iterations", "Solver/Stiffness", "Solver/Tangent Iterations", "Solver/Tangent Check Iteration",
      "Solver/Tangent Stall Iterations", "Solver/Unloading Checks", "Solver/Tangent Stall Rescue", "Solver/Stall Acceptance Factor",
      "Solver/Stagnation Iterations", "Solver/Line Search", "Solver/Maximum Damage Increment", "Solver/Verbose",
      "Output/State Interval", "Output/Checkpoint Interval", "Output/Trace Cut-Backs", "Output/Peak State", "Output/File", "Output/Plot",
      "Output/Plot Slice z"};
  std::set<std::string> keys;
  collectKeys(run::runSchema().root(), "", keys);
  EXPECT_EQ(keys, compared);
}

TEST(RunDefaults, TheLowLevelStructsAgreeWithTheRunSettings) {
  // A library user who builds the model from the low-level structs gets the run's model.
  const coupling::MaterialSettings m;
  const coupling::ElasticConstants e = m.elasticConstants(), ed;
  EXPECT_EQ(e.matrixModulus, ed.matrixModulus);
  EXPECT_EQ(e.aggregateModulus, ed.aggregateModulus);
  EXPECT_EQ(e.alpha, ed.alpha);
  const core::CslParameters c = m.cslParameters(), cd;
  EXPECT_EQ(c.alpha, cd.alpha);
  EXPECT_EQ(c.ft, cd.ft);
  EXPECT_EQ(c.fs, cd.fs);
  EXPECT_EQ(c.gt, cd.gt);
  EXPECT_EQ(c.gs, cd.gs);
  EXPECT_EQ(c.fc, cd.fc);
  EXPECT_DOUBLE_EQ(c.kc, cd.kc);
}

TEST(RunRules, TangentWithCholeskyIsRefusedByTheLibraryAsByTheCommandLine) {
  run::RunInput tiny = run::runInputFromParameters(run::validateRunInput(input::parseYaml(kTinyBeam, "tiny.yaml")));
  coupling::FractureRunSettings& s = tiny.settings;
  s.solver.path.stiffness = coupling::StiffnessKind::Tangent;
  s.solver.linear.choice = coupling::LinearSolverChoice::DirectCholesky;
  try {
    s.validate();
    ADD_FAILURE() << "validate() accepted the tangent with the Cholesky solver";
  } catch (const coupling::SettingError& e) {
    EXPECT_EQ(e.key(), "Solver/Stiffness");
    EXPECT_EQ(e.value(), "'Tangent'");
    EXPECT_NE(e.rule().find("(got 'Cholesky')"), std::string::npos) << e.rule();
  }
  // The analysis validates before it builds anything.
  EXPECT_THROW(coupling::FractureAnalysis(s, MPI_COMM_SELF), coupling::SettingError);
  // The parameter-list entry point names the key under the root, as `mesofrac run` does.
  try {
    run::runFracture(run::validateRunInput(input::parseYaml(std::string(kTinyBeam) + "  Solver:\n    Stiffness: Tangent\n    Linear Solver: Cholesky\n",
                                                              "tiny.yaml")),
                     MPI_COMM_SELF);
    ADD_FAILURE() << "runFracture accepted the tangent with the Cholesky solver";
  } catch (const input::InputError& e) {
    EXPECT_EQ(e.path(), "mesofrac/Solver/Stiffness");
    EXPECT_NE(std::string(e.what()).find("got 'Tangent'; the consistent tangent is not symmetric"), std::string::npos) << e.what();
  }
}

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  ::testing::InitGoogleTest(&argc, argv);
  const int status = RUN_ALL_TESTS();
  MPI_Finalize();
  return status;
}
