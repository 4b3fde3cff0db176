#include "run_parameters.hpp"

#include <sstream>

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::app {

namespace {
using input::Schema;

using input::numberText;
}  // namespace

void declareRunParameters(Schema& schema) {
  Teuchos::ParameterList& m = schema.root().sublist("Material", false, "The discrete model's contacts (model.md 2-3)");
  Schema::declare(m, "Matrix Modulus", 29.1e9,
                  "E_c, Pa (EVSB 2015: 25 GPa; 29.1 GPa with Alpha 0.266 gives E = 36.5 GPa, nu = 0.19 on our grains, "
                  "`mesofrac calibrate`)",
                  input::positiveReal());
  Schema::declare(m, "Aggregate To Matrix Modulus Ratio", 3.0, "E_a / E_c (EVSB 2015: 3)", input::positiveReal());
  Schema::declare(m, "Alpha", 0.266, "E_T / E_N (EVSB 2015: 0.29)", input::realInRange(0, false, 2, true));
  Schema::declare(m, "Tensile Strength", 2.5e6, "f_t, Pa (EVSB 2015: identified; this default is a placeholder)",
                  input::positiveReal());
  Schema::declare(m, "Tensile Fracture Energy", 30.0, "G_t, J/m^2 (EVSB 2015: identified; placeholder)", input::positiveReal());
  Schema::declare(m, "Shear Strength Ratio", 3.0, "f_s / f_t (EVSB 2015: 3)", input::positiveReal());
  Schema::declare(m, "Shear Energy Ratio", 16.0, "G_s / G_t (EVSB 2015: 16)", input::positiveReal());
  Schema::declare(m, "Compressive Strength Ratio", 16.0, "f_c / f_t (EVSB 2015: 16)", input::positiveReal());
  Schema::declare(m, "Compressive Hardening Ratio", 0.26, "K_c / E_c (EVSB 2015: 0.26)", input::positiveReal());
  Schema::declare(m, "Density", 2400.0, "mass density for the self-weight, kg/m^3", input::realInRange(0, true, 1e5, true));

  Teuchos::ParameterList& rf = schema.root().sublist("Random Field", false,
                                                    "Random multiplier H of f_t, f_s, G_t, G_s per contact (EVSB 2015 2.3)");
  Schema::declare(rf, "Library File", std::string("none"),
                  "result file of `mesofrac field` whose library (/field) gives H at the facet centroids; 'none': H = 1",
                  input::nonEmptyString());
  Schema::declare(rf, "Realization", 0, "which realization of the library", input::integerInRange(0, 1000000));
  Schema::declare(rf, "Offset", Teuchos::Array<double>(Teuchos::tuple(0.0, 0.0, 0.0)),
                  "added to the beam coordinates to get the field's coordinates, m",
                  input::realArray(3, -1e300, false, 1e300, false));
  Schema::declare(rf, "Normalize Variance", false, "divide the EOLE field by its pointwise standard deviation", input::boolean());

  Teuchos::ParameterList& fe = schema.root().sublist("Finite Elements", false, "The elastic hex8 region outside the band");
  Schema::declare(fe, "Young Modulus", 36.5e9, "E of the FE region, Pa (EVSB 2015: 36.5 GPa)", input::positiveReal());
  Schema::declare(fe, "Poisson Ratio", 0.19, "nu of the FE region (EVSB 2015: 0.19)", input::realInRange(-1, false, 0.5, false));
  Schema::declare(fe, "Element Size", 0.005, "target hex8 size along x, m (y, z follow the interface grid)", input::positiveReal());
  Schema::declare(fe, "Interface Rotations", std::string("Slaved"),
                  "rotations of the band's interface particles (the FE nodes on the band faces): 'Slaved' (1/2 curl of the "
                  "FE displacements at the node, averaged over its hex8) or 'Free' (own DOFs held by the particle's facets "
                  "only, as in OAS; concentrates stress at the interface of coarse models; needs Interface Subdivision 1)",
                  input::oneOf({"Slaved", "Free"}));
  Schema::declare(fe, "Interface Contacts", std::string("Damaging"),
                  "the contacts between grains and the interface particles: 'Damaging' (the CSL law of the band; their "
                  "facets tile the interface plane, a flat crack path weaker than the bulk: unnotched Hoover Ce and Be "
                  "with D/2 bands cracked along it) or 'Elastic' (never damage; a crack that has to cross them is held: "
                  "the run warns when, under their law, one would be past a damage of 0.9 and they would have dissipated "
                  "over 10 % of the energy)",
                  input::oneOf({"Damaging", "Elastic"}));

  Teuchos::ParameterList& l = schema.root().sublist("Loading", false, "Supports, loading plate, self-weight and path control");
  Schema::declare(l, "Control", std::string("CMOD"),
                  "'CMOD' (notched beams: crack-mouth opening), 'Gauge' (shallow or no notch: the largest opening of "
                  "adjacent bottom gauges, EVSB 2015 section 4), 'Displacement' (of the loading plate) or 'Load'",
                  input::oneOf({"CMOD", "Gauge", "Displacement", "Load"}));
  Schema::declare(l, "Self-Weight", true, "apply the self-weight first", input::boolean());
  Schema::declare(l, "Plate Width", 0.01, "width along x of the rigid loading plate on the top at mid-span, m", input::positiveReal());
  Schema::declare(l, "CMOD Gauge Length", 0.01,
                  "base of the crack-mouth gauge (notched beams), or of the finite-base gauge across mid-span on an unnotched beam (as "
                  "the experiment's): mean u_x of the bottom nodes within half of it on each side, m",
                  input::positiveReal());
  Schema::declare(l, "Gauge Length", 0.01, "Gauge control: base of each bottom gauge, m", input::positiveReal());
  Schema::declare(l, "Gauge Count", 7, "Gauge control: number of adjacent gauges, centred at mid-span",
                  input::integerInRange(1, 1000));
  Schema::declare(l, "Initial Increment", 2e-6, "first control increment (m for CMOD and Displacement, N for Load)",
                  input::positiveReal());
  Schema::declare(l, "Minimum Increment", 1e-9, "a step cut back below this ends the run", input::positiveReal());
  Schema::declare(l, "Maximum Increment", 2e-5, "increments grow by 1.5 after easy steps up to this", input::positiveReal());
  Schema::declare(l, "Fast Iterations", 20, "a step that converges in fewer Newton iterations grows the next increment",
                  input::integerInRange(1, 1000));
  Schema::declare(l, "Damage Increment Target", 0.0,
                  "if above 0, the next increment is scaled so that the largest damage increment of a contact in a step stays "
                  "near this fraction of Solver/Maximum Damage Increment (growth limited, refused steps retried at the scaled "
                  "increment instead of half; with 0.8 a tangent run on Hoover Da reached CMOD 0.014 mm in 95 s instead of 132 s); 0: growth by 1.5 "
                  "after easy steps and halving after failed ones",
                  input::realInRange(0, true, 1, false));
  Schema::declare(l, "Dissipation Control", std::string("Off"),
                  "'After Peak': from the first step below the maximum load (or a step under Control cut back 3 times), each "
                  "step prescribes the energy it dissipates (energy release arc-length control: follows snap-backs); its first "
                  "increment is the last step's dissipation, then it grows by 1.5 after easy steps while Control moves less than "
                  "Maximum Increment per step; needs Solver/Stiffness: Tangent. 'Off': Control throughout",
                  input::oneOf({"Off", "After Peak"}));
  Schema::declare(l, "Energy Release Load Change", 0.5,
                  "under energy release control, a step whose load changes by more than this fraction of the load before it is "
                  "refused and cut back: unloading along the secant dissipates nothing, so a small prescribed dissipation does "
                  "not exclude a far-away, unloaded equilibrium (the tiny beam with backtracking jumped from 961 N to 215 N in "
                  "one step and 'completed'; the largest change of a kept step in the measured runs was 0.14); 0: never",
                  input::realInRange(0, true, 1e6, true));
  Schema::declare(l, "Energy Release Secant Ratio", 20.0,
                  "under energy release control, a step whose load falls by more than 1 % and by more than this many times its "
                  "prescribed dissipation relative to the elastic energy, (|dP|/P) / (dD/E), is refused and cut back: along the "
                  "secant the ratio is infinite, on a softening branch about 1 (at most 0.93 in the measured runs); Hoover Ce with "
                  "a D/2 band unloaded along its secant in 10 % steps at 600-750 and 'completed'; 0: never",
                  input::realInRange(0, true, 1e12, true));
  Schema::declare(l, "Stop Fraction", 0.3, "the run ends when the load falls below this fraction of its maximum",
                  input::realInRange(0, true, 1, false));
  Schema::declare(l, "Maximum Control", 0.01, "the run ends when the control variable reaches this (m or N)", input::positiveReal());
  Schema::declare(l, "Maximum Steps", 2000, "the run ends after this many steps", input::integerInRange(1, 10000000));

  Teuchos::ParameterList& s = schema.root().sublist("Solver", false, "Linear and nonlinear solvers");
  Schema::declare(s, "Linear Solver", std::string("Cholesky"),
                  "'Cholesky' (sparse direct: ShyLU Tacho on rank 0 with a Scotch nested-dissection ordering; "
                  "secant stiffness only; its memory grows as about DOFs^1.4: prefer CG+MueLu beyond ~1e5 DOFs), "
                  "'CG+Cholesky' (secant: CG preconditioned by Cholesky factors kept over several Newton iterations, see "
                  "Reuse Factors), "
                  "'GMRES+Cholesky' (for the tangent: GMRES right-preconditioned by the Cholesky factors of the secant), 'CG+MueLu', 'GMRES+MueLu', 'CG+Ifpack2' (Belos through Stratimikos) or 'KLU2' (Amesos2, elastic "
                  "tests only)",
                  input::oneOf({"CG+MueLu", "GMRES+MueLu", "CG+Ifpack2", "Cholesky", "CG+Cholesky", "GMRES+Cholesky", "KLU2"}));
  Schema::declare(s, "Factor Reuse", std::string("Cost"),
                  "CG+Cholesky and GMRES+Cholesky: when the Cholesky factors of an earlier Newton iteration give way to new ones. "
                  "'Iteration Limit': when a solve needed more than Reuse Factors Krylov iterations per right-hand side; 'Cost': "
                  "when the last solve's iterations per right-hand side exceed the average since the last factorization, the "
                  "factorization counted as Factorization Cost iterations (fewer factorizations where they are expensive)",
                  input::oneOf({"Iteration Limit", "Cost"}));
  Schema::declare(s, "Factorization Cost", 0.0,
                  "Factor Reuse 'Cost': what one factorization costs, in Krylov iterations of one right-hand side; 0: estimated "
                  "from the factor's flops (printed at the end of the run)",
                  input::realInRange(0, true, 1e9, true));
  Schema::declare(s, "Reuse Factors", 10,
                  "Factor Reuse 'Iteration Limit': the Cholesky factors of an earlier Newton iteration precondition the next "
                  "solves while a solve needs at most this many Krylov iterations per right-hand side (a solve that fails with "
                  "them is redone with new ones); 0: new factors at every Newton iteration",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Linear Tolerance", 1e-7, "relative residual of the Krylov solvers", input::realInRange(0, false, 1e-2, true));
  Schema::declare(s, "Linear Forcing", 0.1,
                  "inexact Newton: the Krylov solves of a Newton direction stop once its linear residual is below this "
                  "fraction of what Tolerance allows (Linear Forcing x Tolerance x the applied load norm, half for K^-1 F and "
                  "half for the load column K^-1 f_ref times the load correction; each at most 1e-2 of its right-hand side, "
                  "never tighter than Linear Tolerance), instead of solving every direction to Linear Tolerance (Hoover Da "
                  "to 30 % post-peak: the same steps, Newton iterations and cut-backs with half the GMRES iterations). 0: "
                  "every solve to Linear Tolerance (the default until 2026-12-17)",
                  input::realInRange(0, true, 1, true));
  Schema::declare(s, "Linear Maximum Iterations", 1000,
                  "Krylov iterations per solve; an unconverged solve still gives NOX a Newton direction",
                  input::integerInRange(1, 1000000));
  Schema::declare(s, "Tolerance", 1e-4, "relative out-of-balance force that ends the Newton iterations (NOX)",
                  input::realInRange(0, false, 0.1, true));
  Schema::declare(s, "Out-of-Balance Reference", std::string("Current Load"),
                  "what Tolerance is relative to: 'Current Load' (the norm of the applied loads of the iterate) or "
                  "'Largest Load' (of the largest plate load so far, when larger: after the peak the criterion does not "
                  "tighten as the load falls; at 30 % post-peak the same relative tolerance allows 3.3x the force)",
                  input::oneOf({"Current Load", "Largest Load"}));
  Schema::declare(s, "Maximum Iterations", 80, "Newton iterations before a step is cut back", input::integerInRange(1, 100000));
  Schema::declare(s, "Stiffness", std::string("Secant"),
                  "Newton matrix: 'Secant' (damaged secant, symmetric: any linear solver) or 'Tangent' (consistent "
                  "tangent, not symmetric: needs 'GMRES+Cholesky' or 'GMRES+MueLu')",
                  input::oneOf({"Secant", "Tangent"}));
  Schema::declare(s, "Tangent Iterations", 20,
                  "with the tangent: Newton iterations before the step is retried with the secant at the same increment",
                  input::integerInRange(1, 100000));
  Schema::declare(s, "Tangent Check Iteration", 0,
                  "with the tangent: an attempt whose out-of-balance after this many Newton iterations is not below the one "
                  "after the first is given up (then the secant fallback, or under energy release control a cut-back), for "
                  "beams whose failing tangent attempts wander for minutes; 0: never (the default: the stall rule below catches "
                  "more such attempts)",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Tangent Stall Iterations", 6,
                  "with the tangent: an attempt whose smallest out-of-balance has not halved in this many Newton iterations "
                  "is given up (then the secant fallback, or under energy release control a cut-back): a contact flipping "
                  "between loading and unloading makes the tangent cycle (2.8, 62, 2.8, 62, ...) below NOX's stagnation test "
                  "and the check iteration (the tiny energy release beam: the same path with 41 % fewer Krylov iterations); "
                  "0: never",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Unloading Checks", 0,
                  "with the tangent and Tangent Stall Rescue: a stalled attempt that backtracking did not rescue (or any, "
                  "with 'Line Search: Backtrack') goes on once more from its best iterate with backtracking, each Newton "
                  "direction solved again up to this many times with the softening contacts it unloads (damage growing at "
                  "the iterate but not at the end of the full step) taken by their secant, the branch the step puts them "
                  "on: such contacts make the full steps of a stalled attempt land far off and come back (a period-2 "
                  "cycle). Each check costs a linear solve; 0: never (the default). Measured on the tiny beam and Hoover De: README",
                  input::integerInRange(0, 100));
  Schema::declare(s, "Tangent Stall Rescue", true,
                  "with the tangent and 'Line Search: None': an attempt given up by the stall rule goes on from its best "
                  "iterate with backtracking on ||F|| for up to Tangent Iterations more, before the secant fallback or a "
                  "cut-back (a cycle such as 1.09e-4, 1.34e-4, 1.0e-3, 1.09e-4, ... against the tolerance 1e-4 on Hoover Ce "
                  "and De past the peak)",
                  input::boolean());
  Schema::declare(s, "Stall Acceptance Factor", 1.0,
                  "with the tangent: an attempt given up by the stall rule (after the stall rescue) is accepted at its best "
                  "iterate when that iterate's out-of-balance is below this many times Tolerance; every other check of a "
                  "step still applies, and the history's residual column shows it. 1: never (the default: with 10 the "
                  "accepted out-of-balances of Hoover Ca crept up from step to step, 1.7e-4 to 1.0e-3 in 5 steps, each "
                  "accepted state being where the next step's Newton cycle starts; on the tiny beam it let no more "
                  "energy release runs reach 30 % post-peak)",
                  input::realInRange(1, true, 1e6, true));
  Schema::declare(s, "Stagnation Iterations", 10,
                  "a step whose out-of-balance force did not decrease in this many consecutive Newton iterations is cut back at "
                  "once instead of after Maximum Iterations (NOX's stagnation test); 0: never",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Line Search", std::string("None"),
                  "'None' (full Newton steps) or 'Backtrack' (NOX: halve the step until the out-of-balance decreases)",
                  input::oneOf({"None", "Backtrack"}));
  Schema::declare(s, "Maximum Damage Increment", 0.5, "a step in which a contact's damage grows more is cut back",
                  input::realInRange(0, false, 1, true));
  Teuchos::ParameterList& out = schema.root().sublist("Output");
  Schema::declare(out, "State Interval", 10, "run: save displacements and damage every this many steps (and the last)",
                  input::integerInRange(1, 1000000));
  Schema::declare(out, "Checkpoint Interval", 10,
                  "run: write RESULT.checkpoint.h5 every this many steps (0: never); resume with `mesofrac run --restart`",
                  input::integerInRange(0, 1000000));
  schema.require("Specimen/Depth", "run");
}

RunJob runJobFromParameters(const Teuchos::ParameterList& p) {
  RunJob job;
  job.meso = meshJobFromParameters(p);
  const std::string root = p.name();
  if (job.meso.specimen.kind != core::Specimen::Kind::ThreePointBendBeam)
    throw input::InputError(root + "/Specimen/Type", "'Prism'", "a run breaks a beam: set Type: Three-Point Bend Beam");
  const auto& m = p.sublist("Material");
  job.discrete.matrixModulus = m.get<double>("Matrix Modulus");
  job.discrete.aggregateModulus = m.get<double>("Aggregate To Matrix Modulus Ratio") * job.discrete.matrixModulus;
  job.discrete.alpha = m.get<double>("Alpha");
  core::CslParameters& c = job.csl;
  c.alpha = job.discrete.alpha;
  c.ft = m.get<double>("Tensile Strength");
  c.gt = m.get<double>("Tensile Fracture Energy");
  c.fs = m.get<double>("Shear Strength Ratio") * c.ft;
  c.gs = m.get<double>("Shear Energy Ratio") * c.gt;
  c.fc = m.get<double>("Compressive Strength Ratio") * c.ft;
  c.kc = m.get<double>("Compressive Hardening Ratio") * job.discrete.matrixModulus;
  job.density = m.get<double>("Density");

  const auto& fe = p.sublist("Finite Elements");
  job.feYoungModulus = fe.get<double>("Young Modulus");
  job.fePoissonRatio = fe.get<double>("Poisson Ratio");
  job.elementSize = fe.get<double>("Element Size");
  job.interfaceRotations = fe.get<std::string>("Interface Rotations") == "Free" ? coupling::InterfaceRotations::Free
                                                                                : coupling::InterfaceRotations::Slaved;
  job.interfaceContacts = fe.get<std::string>("Interface Contacts") == "Elastic" ? coupling::InterfaceContacts::Elastic
                                                                                : coupling::InterfaceContacts::Damaging;
  if (job.interfaceRotations == coupling::InterfaceRotations::Free && job.meso.placement.interfaceSubdivision == 0)
    job.meso.placement.interfaceSubdivision = 1;  // automatic: the only one free rotations allow
  if (job.interfaceRotations == coupling::InterfaceRotations::Free && job.meso.placement.interfaceSubdivision != 1)
    throw input::InputError(root + "/Finite Elements/Interface Rotations", "'Free'",
                            "free rotations need Meso-Structure/Interface Subdivision: 1 (the particles between FE "
                            "nodes have no translations of their own), not " +
                                std::to_string(job.meso.placement.interfaceSubdivision));

  const auto& l = p.sublist("Loading");
  const std::string control = l.get<std::string>("Control");
  job.control = control == "CMOD"    ? RunControl::Cmod
                : control == "Gauge" ? RunControl::Gauge
                : control == "Load"  ? RunControl::Load
                                     : RunControl::Displacement;
  if (job.control == RunControl::Cmod && !job.meso.specimen.hasNotch())
    throw input::InputError(root + "/Loading/Control", "'CMOD'",
                            "CMOD control needs a notch (Specimen/Notch Depth > 0); use 'Displacement' or 'Load'");
  job.selfWeight = l.get<bool>("Self-Weight");
  job.plateWidth = l.get<double>("Plate Width");
  job.cmodGaugeLength = l.get<double>("CMOD Gauge Length");
  job.gaugeLength = l.get<double>("Gauge Length");
  job.gaugeCount = l.get<int>("Gauge Count");
  if (job.control == RunControl::Gauge && job.gaugeCount * job.gaugeLength > job.meso.specimen.bandWidth)
    throw input::InputError(root + "/Loading/Gauge Count", std::to_string(job.gaugeCount),
                            "the gauges (Gauge Count x Gauge Length = " + numberText(job.gaugeCount * job.gaugeLength) +
                                " m) must lie on the discrete band of width " + numberText(job.meso.specimen.bandWidth) + " m");
  job.initialIncrement = l.get<double>("Initial Increment");
  job.minimumIncrement = l.get<double>("Minimum Increment");
  job.maximumIncrement = l.get<double>("Maximum Increment");
  job.fastIterations = l.get<int>("Fast Iterations");
  job.damageIncrementTarget = l.get<double>("Damage Increment Target");
  job.dissipationAfterPeak = l.get<std::string>("Dissipation Control") == "After Peak";
  job.path.energyReleaseLoadChange = l.get<double>("Energy Release Load Change");
  job.path.energyReleaseSecantRatio = l.get<double>("Energy Release Secant Ratio");
  job.stopFraction = l.get<double>("Stop Fraction");
  job.maximumControl = l.get<double>("Maximum Control");
  job.maximumSteps = l.get<int>("Maximum Steps");
  if (job.minimumIncrement > job.initialIncrement)
    throw input::InputError(root + "/Loading/Minimum Increment", numberText(job.minimumIncrement),
                            "must not exceed Initial Increment = " + numberText(job.initialIncrement));
  if (job.initialIncrement > job.maximumIncrement)
    throw input::InputError(root + "/Loading/Initial Increment", numberText(job.initialIncrement),
                            "must not exceed Maximum Increment = " + numberText(job.maximumIncrement));
  if (job.plateWidth >= job.meso.specimen.bandWidth)
    throw input::InputError(root + "/Loading/Plate Width", numberText(job.plateWidth),
                            "the plate must lie on the discrete band: less than Specimen/Band Width = " +
                                numberText(job.meso.specimen.bandWidth));
  if (job.cmodGaugeLength >= job.meso.specimen.bandWidth)
    throw input::InputError(root + "/Loading/CMOD Gauge Length", numberText(job.cmodGaugeLength),
                            "the gauge must lie on the discrete band: less than Specimen/Band Width = " +
                                numberText(job.meso.specimen.bandWidth));

  const auto& s = p.sublist("Solver");
  const std::string linear = s.get<std::string>("Linear Solver");
  job.linear.choice = linear == "KLU2"          ? coupling::LinearSolverChoice::DirectKlu2
                      : linear == "Cholesky"    ? coupling::LinearSolverChoice::DirectCholesky
                      : linear == "CG+Cholesky" ? coupling::LinearSolverChoice::CgCholesky
                      : linear == "GMRES+Cholesky" ? coupling::LinearSolverChoice::GmresCholesky
                      : linear == "CG+Ifpack2"  ? coupling::LinearSolverChoice::CgIfpack2
                      : linear == "GMRES+MueLu" ? coupling::LinearSolverChoice::GmresMueLu
                                                : coupling::LinearSolverChoice::CgMueLu;
  job.linear.tolerance = s.get<double>("Linear Tolerance");
  job.linear.maxIterations = s.get<int>("Linear Maximum Iterations");
  job.path.linearForcing = s.get<double>("Linear Forcing");
  job.linear.reuseFactors = s.get<int>("Reuse Factors");
  job.linear.factorReuse = s.get<std::string>("Factor Reuse") == "Cost" ? coupling::LinearSolverSettings::FactorReuse::Cost
                                                                        : coupling::LinearSolverSettings::FactorReuse::IterationLimit;
  job.linear.factorizationCost = s.get<double>("Factorization Cost");
  job.path.tolerance = s.get<double>("Tolerance");
  job.path.maxIterations = s.get<int>("Maximum Iterations");
  job.balanceAgainstLargestLoad = s.get<std::string>("Out-of-Balance Reference") == "Largest Load";
  job.path.maxDamageIncrement = s.get<double>("Maximum Damage Increment");
  job.path.stiffness = s.get<std::string>("Stiffness") == "Tangent" ? coupling::StiffnessKind::Tangent : coupling::StiffnessKind::Secant;
  job.path.tangentIterations = s.get<int>("Tangent Iterations");
  job.path.stagnationIterations = s.get<int>("Stagnation Iterations");
  job.path.tangentCheckIteration = s.get<int>("Tangent Check Iteration");
  job.path.tangentStallIterations = s.get<int>("Tangent Stall Iterations");
  job.path.stallRescue = s.get<bool>("Tangent Stall Rescue");
  job.path.unloadingChecks = s.get<int>("Unloading Checks");
  job.path.stallAcceptanceFactor = s.get<double>("Stall Acceptance Factor");
  job.path.lineSearch = s.get<std::string>("Line Search") == "Backtrack" ? coupling::LineSearchKind::Backtrack : coupling::LineSearchKind::None;
  if (job.linear.choice == coupling::LinearSolverChoice::DirectKlu2)
    throw input::InputError(root + "/Solver/Linear Solver", "'KLU2'",
                            "not for runs: Amesos2 KLU2 (Trilinos 13.2) returned wrong solutions for the coupled beam here; "
                            "use 'Cholesky', 'CG+MueLu' or 'GMRES+MueLu'");
  if (job.path.stiffness == coupling::StiffnessKind::Tangent &&
      (job.linear.choice == coupling::LinearSolverChoice::CgMueLu || job.linear.choice == coupling::LinearSolverChoice::CgIfpack2 ||
       job.linear.choice == coupling::LinearSolverChoice::DirectCholesky || job.linear.choice == coupling::LinearSolverChoice::CgCholesky))
    throw input::InputError(root + "/Solver/Stiffness", "'Tangent'",
                            "the consistent tangent is not symmetric: set Solver/Linear Solver to 'GMRES+Cholesky' or 'GMRES+MueLu' (got '" +
                                linear + "')");
  if (job.dissipationAfterPeak && job.path.stiffness != coupling::StiffnessKind::Tangent)
    throw input::InputError(root + "/Loading/Dissipation Control", "'After Peak'",
                            "energy release control needs Solver/Stiffness: Tangent (with the secant its iteration does not "
                            "converge) and a GMRES solver such as 'GMRES+Cholesky'");
  if (job.linear.tolerance > job.path.tolerance)
    throw input::InputError(root + "/Solver/Linear Tolerance", numberText(job.linear.tolerance),
                            "must not exceed Solver/Tolerance = " + numberText(job.path.tolerance) +
                                " (the out-of-balance force cannot fall below the linear solver's error)");
  job.stateInterval = p.sublist("Output").get<int>("State Interval");
  job.checkpointInterval = p.sublist("Output").get<int>("Checkpoint Interval");
  const auto& rf = p.sublist("Random Field");
  const std::string library = rf.get<std::string>("Library File");
  job.field.libraryFile = library == "none" ? std::string() : library;
  job.field.realization = rf.get<int>("Realization");
  const auto offset = rf.get<Teuchos::Array<double>>("Offset");
  for (int d = 0; d < 3; ++d) job.field.offset[static_cast<std::size_t>(d)] = offset[static_cast<std::size_t>(d)];
  job.field.normalizeVariance = rf.get<bool>("Normalize Variance");
  return job;
}

}  // namespace mesofrac::app
