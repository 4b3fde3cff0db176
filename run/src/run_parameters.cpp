#include "mesofrac/run/run_parameters.hpp"

#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/input/input_error.hpp"

namespace mesofrac::run {

namespace {
using input::Schema;
using namespace coupling;

template <class E, std::size_t N>
Teuchos::RCP<const input::Validator> oneOf(const ChoiceTable<E, N>& table) {
  return input::oneOf(choiceNames(table));
}

template <class E, std::size_t N>
E choice(const Teuchos::ParameterList& list, const std::string& key, const ChoiceTable<E, N>& table) {
  return choiceValue(table, list.get<std::string>(key));  // the validator admitted only names of the table
}
}  // namespace

void declareRunParameters(Schema& schema) {
  const FractureRunSettings d;  // the defaults
  const MaterialSettings& md = d.material;
  Teuchos::ParameterList& m = schema.root().sublist("Material", false, "The discrete model's contacts (doc/model.md)");
  Schema::declare(m, "Matrix Modulus", md.matrixModulus,
                  "E_c, Pa (EVSB 2015: 25 GPa; 29.1 GPa with Alpha 0.266 gives E = 36.5 GPa, nu = 0.19 on the default grains, "
                  "`mesofrac calibrate`)",
                  input::positiveReal());
  Schema::declare(m, "Aggregate To Matrix Modulus Ratio", md.aggregateToMatrixRatio, "E_a / E_c (EVSB 2015: 3)", input::positiveReal());
  Schema::declare(m, "Alpha", md.alpha, "E_T / E_N (EVSB 2015: 0.29)", input::realInRange(0, false, 2, true));
  Schema::declare(m, "Tensile Strength", md.tensileStrength, "f_t, Pa (EVSB 2015: identified from experiments; this default is a placeholder)",
                  input::positiveReal());
  Schema::declare(m, "Tensile Fracture Energy", md.tensileFractureEnergy,
                  "G_t, J/m^2 (EVSB 2015: identified from experiments; this default is a placeholder)", input::positiveReal());
  Schema::declare(m, "Shear Strength Ratio", md.shearStrengthRatio, "f_s / f_t (EVSB 2015: 3)", input::positiveReal());
  Schema::declare(m, "Shear Energy Ratio", md.shearEnergyRatio, "G_s / G_t (EVSB 2015: 16)", input::positiveReal());
  Schema::declare(m, "Compressive Strength Ratio", md.compressiveStrengthRatio, "f_c / f_t (EVSB 2015: 16)", input::positiveReal());
  Schema::declare(m, "Compressive Hardening Ratio", md.compressiveHardeningRatio, "K_c / E_c (EVSB 2015: 0.26)", input::positiveReal());
  Schema::declare(m, "Density", md.density, "mass density for the self-weight, kg/m^3", input::realInRange(0, true, 1e5, true));

  const FacetFieldSpec fd;
  Teuchos::ParameterList& rf = schema.root().sublist("Random Field", false,
                                                    "Random multiplier H of f_t, f_s, G_t, G_s per contact (EVSB 2015 2.3)");
  Schema::declare(rf, "Library File", std::string("none"),
                  "result file of `mesofrac field` whose library (/field) gives H at the facet centroids; 'none': H = 1",
                  input::nonEmptyString());
  Schema::declare(rf, "Realization", fd.realization, "which realization of the library", input::integerInRange(0, 1000000));
  Schema::declare(rf, "Offset", Teuchos::Array<double>(Teuchos::tuple(fd.offset[0], fd.offset[1], fd.offset[2])),
                  "added to the beam coordinates to get the field's coordinates, m", input::realArray(3, -1e300, false, 1e300, false));
  Schema::declare(rf, "Normalize Variance", fd.normalizeVariance, "divide the EOLE field by its pointwise standard deviation",
                  input::boolean());

  const FiniteElementSettings& fed = d.finiteElements;
  Teuchos::ParameterList& fe = schema.root().sublist("Finite Elements", false, "The elastic hex8 region outside the band");
  Schema::declare(fe, "Young Modulus", fed.youngModulus, "E of the FE region, Pa (EVSB 2015: 36.5 GPa)", input::positiveReal());
  Schema::declare(fe, "Poisson Ratio", fed.poissonRatio, "nu of the FE region (EVSB 2015: 0.19)", input::realInRange(-1, false, 0.5, false));
  Schema::declare(fe, "Element Size", fed.elementSize, "target hex8 size along x at the band, m (y, z follow the interface grid)",
                  input::positiveReal());
  Schema::declare(fe, "Grading Ratio", fed.gradingRatio,
                  "growth of the hex8 size along x per element away from the band (1: uniform Element Size); the last "
                  "lengths before the support line and the beam end are scaled to meet them",
                  input::realInRange(1, true, 3, true));
  Schema::declare(fe, "Maximum Element Size", fed.maximumElementSize,
                  "Grading Ratio > 1: the largest hex8 size along x, m (at least Element Size)", input::positiveReal());
  Schema::declare(fe, "Incompatible Modes", fed.incompatibleModes,
                  "hex8 with Wilson's incompatible modes (condensed in the element; no bending lock of elongated "
                  "elements, exact pure bending of a rectangular one) instead of the standard trilinear element",
                  input::boolean());
  Schema::declare(fe, "Interface Rotations", choiceName(kInterfaceRotationNames, fed.interfaceRotations),
                  "rotations of the band's interface particles (the FE nodes on the band faces): 'Slaved' (1/2 curl of the "
                  "FE displacements at the node, averaged over its hex8) or 'Free' (own DOFs held by the particle's facets "
                  "only, as in OAS; concentrates stress at the interface of coarse models; needs Interface Subdivision 1)",
                  oneOf(kInterfaceRotationNames));
  Schema::declare(fe, "Interface Contacts", choiceName(kInterfaceContactNames, fed.interfaceContacts),
                  "the contacts between grains and the interface particles: 'Damaging' (the CSL law of the band; their "
                  "facets tile the interface plane, a flat crack path weaker than the bulk, see doc/validation.md) or "
                  "'Elastic' (never damage; a crack that has to cross them is held: the run warns when, under their law, "
                  "one would be past a damage of 0.9 and they would have dissipated over 10 % of the energy)",
                  oneOf(kInterfaceContactNames));

  const LoadingSettings& ld = d.loading;
  const PathSettings& pd = d.solver.path;
  Teuchos::ParameterList& l = schema.root().sublist("Loading", false, "Supports, loading plate, self-weight and path control");
  Schema::declare(l, "Control", choiceName(kRunControlNames, ld.control),
                  "'CMOD' (notched beams: crack-mouth opening), 'Gauge' (shallow or no notch: the largest opening of "
                  "adjacent bottom gauges, EVSB 2015 section 4), 'Displacement' (of the loading plate) or 'Load'",
                  oneOf(kRunControlNames));
  Schema::declare(l, "Self-Weight", ld.selfWeight, "apply the self-weight first", input::boolean());
  Schema::declare(l, "Plate Width", ld.plateWidth, "width along x of the rigid loading plate on the top at mid-span, m", input::positiveReal());
  Schema::declare(l, "CMOD Gauge Length", ld.cmodGaugeLength,
                  "base of the crack-mouth gauge (notched beams), or of the finite-base gauge across mid-span on an unnotched "
                  "beam (as the experiment's): mean u_x of the bottom nodes within half of it on each side, m",
                  input::positiveReal());
  Schema::declare(l, "Gauge Length", ld.gaugeLength, "Gauge control: base of each bottom gauge, m", input::positiveReal());
  Schema::declare(l, "Gauge Count", ld.gaugeCount, "Gauge control: number of adjacent gauges, centred at mid-span",
                  input::integerInRange(1, 1000));
  Schema::declare(l, "Initial Increment", ld.initialIncrement, "first control increment (m for CMOD, Gauge and Displacement, N for Load)",
                  input::positiveReal());
  Schema::declare(l, "Minimum Increment", ld.minimumIncrement, "a step cut back below this ends the run", input::positiveReal());
  Schema::declare(l, "Maximum Increment", ld.maximumIncrement, "increments grow by 1.5 after easy steps up to this", input::positiveReal());
  Schema::declare(l, "Fast Iterations", ld.fastIterations, "a step that converges in fewer Newton iterations grows the next increment",
                  input::integerInRange(1, 1000));
  Schema::declare(l, "Damage Increment Target", ld.damageIncrementTarget,
                  "if above 0, the next increment is scaled so that the largest damage increment of a contact in a step stays "
                  "near this fraction of Solver/Maximum Damage Increment (growth limited, refused steps retried at the scaled "
                  "increment instead of half); 0: growth by 1.5 after easy steps and halving after failed ones",
                  input::realInRange(0, true, 1, false));
  Schema::declare(l, "Dissipation Control", choiceName(kDissipationControlNames, ld.dissipationControl),
                  "'After Peak': from the first step below the maximum load (or a step under Control cut back 3 times), each "
                  "step prescribes the energy it dissipates (energy release arc-length control: follows snap-backs); its first "
                  "increment is the last step's dissipation, then it grows by 1.5 after easy steps while Control moves less than "
                  "Maximum Increment per step; needs Solver/Stiffness: Tangent. 'Off': Control throughout",
                  oneOf(kDissipationControlNames));
  Schema::declare(l, "Control Fallback", ld.controlFallback,
                  "with Dissipation Control 'After Peak': an energy release step that cannot converge at its minimum increment "
                  "is tried under Control instead (from the control variable's change in the last step, cut back down to Minimum "
                  "Increment), saying so, and energy release control starts again after it; only while the control variable "
                  "grows; false: the run ends there",
                  input::boolean());
  Schema::declare(l, "Energy Release Load Change", pd.energyReleaseLoadChange,
                  "under energy release control, a step whose load changes by more than this fraction of the load before it is "
                  "refused and cut back: unloading along the secant dissipates nothing, so a small prescribed dissipation does "
                  "not exclude a far-away, unloaded equilibrium; 0: never",
                  input::realInRange(0, true, 1e6, true));
  Schema::declare(l, "Energy Release Secant Ratio", pd.energyReleaseSecantRatio,
                  "under energy release control, a step whose load falls by more than 1 % and by more than this many times its "
                  "prescribed dissipation relative to the elastic energy, (|dP|/P) / (dD/E), is refused and cut back: along the "
                  "secant the ratio is infinite, on a softening branch about 1; 0: never",
                  input::realInRange(0, true, 1e12, true));
  Schema::declare(l, "Stop Fraction", ld.stopFraction, "the run ends when the load falls below this fraction of its maximum",
                  input::realInRange(0, true, 1, false));
  Schema::declare(l, "Maximum Control", ld.maximumControl, "the run ends when the control variable reaches this (m or N)",
                  input::positiveReal());
  Schema::declare(l, "Maximum Steps", ld.maximumSteps, "the run ends after this many steps", input::integerInRange(1, 10000000));

  const LinearSolverSettings& lsd = d.solver.linear;
  Teuchos::ParameterList& s = schema.root().sublist("Solver", false, "Linear and nonlinear solvers");
  Schema::declare(s, "Linear Solver", choiceName(kLinearSolverNames, lsd.choice),
                  "'CG+Cholesky' (secant: CG preconditioned by Cholesky factors kept over several Newton iterations, see "
                  "Factor Reuse: the path of 'Cholesky' to round-off with far fewer factorizations), 'Cholesky' (sparse "
                  "direct, a new factorization at every Newton iteration: ShyLU Tacho on rank 0 with a Scotch "
                  "nested-dissection ordering; secant stiffness only; the factors' memory grows as about DOFs^1.4: "
                  "prefer CG+MueLu beyond ~1e5 DOFs), 'GMRES+Cholesky' (for the tangent: GMRES right-preconditioned by the Cholesky factors of "
                  "the secant), 'CG+MueLu', 'GMRES+MueLu', 'CG+Ifpack2' (Belos through Stratimikos) or 'KLU2' (Amesos2, "
                  "elastic tests only)",
                  oneOf(kLinearSolverNames));
  Schema::declare(s, "Factor Reuse", choiceName(kFactorReuseNames, lsd.factorReuse),
                  "CG+Cholesky and GMRES+Cholesky: when the Cholesky factors of an earlier Newton iteration give way to new ones. "
                  "'Iteration Limit': when a solve needed more than Reuse Factors Krylov iterations per right-hand side; 'Cost': "
                  "when the last solve's iterations per right-hand side exceed the average since the last factorization, the "
                  "factorization counted as Factorization Cost iterations (fewer factorizations where they are expensive)",
                  oneOf(kFactorReuseNames));
  Schema::declare(s, "Factor Precision", choiceName(kFactorPrecisionNames, lsd.factorPrecision),
                  "CG+Cholesky and GMRES+Cholesky: the precision of the preconditioner's Cholesky factors. 'Single' halves "
                  "their memory and the memory traffic of the triangular solves; the Krylov solver works in double either way, "
                  "so the solutions meet Linear Tolerance as with 'Double' (the direct 'Cholesky' always factorizes in double)",
                  oneOf(kFactorPrecisionNames));
  Schema::declare(s, "Bordered Solve", choiceName(kBorderedSolveNames, lsd.borderedSolve),
                  "CG+Cholesky and GMRES+Cholesky: how a Newton direction of the path following (dq with the load change dl) "
                  "is solved when inexact (Linear Forcing > 0). 'Augmented': one GMRES solve of the bordered system (not "
                  "symmetric: GMRES with CG+Cholesky too), preconditioned by the bordering of the Cholesky factors (Hoover Da, "
                  "tangent: half the Krylov iterations); 'Two Solves': K a = f_ref and K b = -F_q with the Linear Solver's "
                  "Krylov method, dl from the constraint. The other linear solvers always take two solves",
                  oneOf(kBorderedSolveNames));
  Schema::declare(s, "Factorization Cost", lsd.factorizationCost,
                  "Factor Reuse 'Cost': what one factorization costs, in Krylov iterations of one right-hand side; 0: estimated "
                  "from the factor's flops (printed at the end of the run)",
                  input::realInRange(0, true, 1e9, true));
  Schema::declare(s, "Reuse Factors", lsd.reuseFactors,
                  "Factor Reuse 'Iteration Limit': the Cholesky factors of an earlier Newton iteration precondition the next "
                  "solves while a solve needs at most this many Krylov iterations per right-hand side (a solve that fails with "
                  "them is redone with new ones); 0: new factors at every Newton iteration",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Linear Tolerance", lsd.tolerance, "relative residual of the Krylov solvers", input::realInRange(0, false, 1e-2, true));
  Schema::declare(s, "Linear Forcing", pd.linearForcing,
                  "inexact Newton: the Krylov solves of a Newton direction stop once its linear residual is below this "
                  "fraction of what Tolerance allows (Linear Forcing x Tolerance x the applied load norm, half for K^-1 F and "
                  "half for the load column K^-1 f_ref times the load correction; each at most 1e-2 of its right-hand side, "
                  "never tighter than Linear Tolerance); 0: every solve to Linear Tolerance",
                  input::realInRange(0, true, 1, true));
  Schema::declare(s, "Linear Maximum Iterations", lsd.maxIterations,
                  "Krylov iterations per solve; an unconverged solve still gives NOX a Newton direction", input::integerInRange(1, 1000000));
  Schema::declare(s, "Tolerance", pd.tolerance, "relative out-of-balance force that ends the Newton iterations (NOX)",
                  input::realInRange(0, false, 0.1, true));
  Schema::declare(s, "Out-of-Balance Reference", choiceName(kBalanceReferenceNames, d.solver.balanceReference),
                  "what Tolerance is relative to: 'Current Load' (the norm of the applied loads of the iterate) or "
                  "'Largest Load' (of the largest plate load so far, when larger: after the peak the criterion does not "
                  "tighten as the load falls; at 30 % post-peak the same relative tolerance allows 3.3x the force)",
                  oneOf(kBalanceReferenceNames));
  Schema::declare(s, "Maximum Iterations", pd.maxIterations, "Newton iterations before a step is cut back", input::integerInRange(1, 100000));
  Schema::declare(s, "Stiffness", choiceName(kStiffnessNames, pd.stiffness),
                  "Newton matrix: 'Secant' (damaged secant, symmetric: any linear solver) or 'Tangent' (consistent "
                  "tangent, not symmetric: needs 'GMRES+Cholesky' or 'GMRES+MueLu')",
                  oneOf(kStiffnessNames));
  Schema::declare(s, "Tangent Iterations", pd.tangentIterations,
                  "with the tangent: Newton iterations before the step is retried with the secant at the same increment",
                  input::integerInRange(1, 100000));
  Schema::declare(s, "Tangent Check Iteration", pd.tangentCheckIteration,
                  "with the tangent: the first attempt of a step whose out-of-balance after this many Newton iterations is not "
                  "below the one after the first is given up (then the secant fallback, or under energy release control a "
                  "cut-back); a step already cut back runs the stall rule and its rescue as without it; 0: never",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Tangent Stall Iterations", pd.tangentStallIterations,
                  "with the tangent: an attempt whose smallest out-of-balance has not halved in this many Newton iterations "
                  "is given up (then the secant fallback, or under energy release control a cut-back): a contact flipping "
                  "between loading and unloading makes the tangent cycle below NOX's stagnation test; 0: never",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Unloading Checks", pd.unloadingChecks,
                  "with the tangent and Tangent Stall Rescue: a stalled attempt that backtracking did not rescue (or any, "
                  "with 'Line Search: Backtrack') goes on once more from its best iterate with backtracking, each Newton "
                  "direction solved again up to this many times with the softening contacts it unloads (damage growing at "
                  "the iterate but not at the end of the full step) taken by their secant, the branch the step puts them "
                  "on. Each check costs a linear solve; 0: never",
                  input::integerInRange(0, 100));
  Schema::declare(s, "Tangent Stall Rescue", pd.stallRescue,
                  "with the tangent and 'Line Search: None': an attempt given up by the stall rule goes on from its best "
                  "iterate with backtracking on ||F|| for up to Tangent Stall Iterations more, before the secant fallback or a "
                  "cut-back",
                  input::boolean());
  Schema::declare(s, "Stall Acceptance Factor", pd.stallAcceptanceFactor,
                  "with the tangent: an attempt given up by the stall rule (after the stall rescue) is accepted at its best "
                  "iterate when that iterate's out-of-balance is below this many times Tolerance; every other check of a "
                  "step still applies, and the history's residual column shows it. 1: never (accepted out-of-balances "
                  "can creep up from step to step: doc/validation.md)",
                  input::realInRange(1, true, 1e6, true));
  Schema::declare(s, "Stagnation Iterations", pd.stagnationIterations,
                  "a step whose out-of-balance force did not decrease in this many consecutive Newton iterations is cut back at "
                  "once instead of after Maximum Iterations (NOX's stagnation test); 0: never",
                  input::integerInRange(0, 100000));
  Schema::declare(s, "Line Search", choiceName(kLineSearchNames, pd.lineSearch),
                  "'None' (full Newton steps) or 'Backtrack' (NOX: halve the step until the out-of-balance decreases)",
                  oneOf(kLineSearchNames));
  Schema::declare(s, "Maximum Damage Increment", pd.maxDamageIncrement, "a step in which a contact's damage grows more is cut back",
                  input::realInRange(0, false, 1, true));
  Schema::declare(s, "Accept Damage At Minimum Increment", d.solver.acceptDamageAtMinimum,
                  "a step still refused by Maximum Damage Increment at the minimum increment is taken as it converged (its "
                  "equilibrium is one: a contact that breaks abruptly) and the run goes on, saying so; false: the run ends there",
                  input::boolean());
  Schema::declare(s, "Accept Stall At Minimum Increment", d.solver.stallAcceptanceAtMinimum,
                  "with the tangent: a step whose attempt still stalls at the minimum increment is taken at its best iterate "
                  "when that iterate's out-of-balance is below this many times Tolerance, and the run goes on, saying so "
                  "(a last resort: runs that do not get there are unchanged); 1: the run ends there",
                  input::realInRange(1, true, 1e6, true));
  Schema::declare(s, "Verbose", pd.verbose,
                  "print the solvers' own reports: NOX's out-of-balance at every Newton iteration, MueLu's set-up, Tacho's "
                  "factorization",
                  input::boolean());

  const RunOutputSettings& od = d.output;
  Teuchos::ParameterList& out = schema.root().sublist("Output");
  Schema::declare(out, "State Interval", od.stateInterval, "run: save displacements and damage every this many steps (and the last)",
                  input::integerInRange(1, 1000000));
  Schema::declare(out, "Checkpoint Interval", od.checkpointInterval,
                  "run: write RESULT.checkpoint.h5 every this many steps (0: never); resume with `mesofrac run --restart`",
                  input::integerInRange(0, 1000000));
  Schema::declare(out, "Trace Cut-Backs", od.traceCutBacks, "run: print why every failed attempt of a step failed", input::boolean());
  Schema::declare(out, "Peak State", od.peakState,
                  "run: also save the state (displacements, damage, dissipated energy) of the step with the largest load so far, "
                  "so that the saved states include the one at the peak (a state saved only for this is replaced by the next larger load's)",
                  input::boolean());
  schema.require("Specimen/Depth", "run");
}

input::InputError asInputError(const SettingError& e, const std::string& root) {
  return input::InputError(root + "/" + e.key(), e.value(), e.rule());
}

RunInput runInputFromParameters(const Teuchos::ParameterList& p) {
  RunInput in;
  const MeshJob meso = meshJobFromParameters(p);
  FractureRunSettings& r = in.settings;
  r.specimen = meso.specimen;
  r.mesoStructure = meso.placement;
  in.output = meso.output;
  const std::string root = p.name();

  const auto& m = p.sublist("Material");
  MaterialSettings& mat = r.material;
  mat.matrixModulus = m.get<double>("Matrix Modulus");
  mat.aggregateToMatrixRatio = m.get<double>("Aggregate To Matrix Modulus Ratio");
  mat.alpha = m.get<double>("Alpha");
  mat.tensileStrength = m.get<double>("Tensile Strength");
  mat.tensileFractureEnergy = m.get<double>("Tensile Fracture Energy");
  mat.shearStrengthRatio = m.get<double>("Shear Strength Ratio");
  mat.shearEnergyRatio = m.get<double>("Shear Energy Ratio");
  mat.compressiveStrengthRatio = m.get<double>("Compressive Strength Ratio");
  mat.compressiveHardeningRatio = m.get<double>("Compressive Hardening Ratio");
  mat.density = m.get<double>("Density");

  const auto& fe = p.sublist("Finite Elements");
  r.finiteElements.youngModulus = fe.get<double>("Young Modulus");
  r.finiteElements.poissonRatio = fe.get<double>("Poisson Ratio");
  r.finiteElements.elementSize = fe.get<double>("Element Size");
  r.finiteElements.gradingRatio = fe.get<double>("Grading Ratio");
  r.finiteElements.maximumElementSize = fe.get<double>("Maximum Element Size");
  r.finiteElements.incompatibleModes = fe.get<bool>("Incompatible Modes");
  r.finiteElements.interfaceRotations = choice(fe, "Interface Rotations", kInterfaceRotationNames);
  r.finiteElements.interfaceContacts = choice(fe, "Interface Contacts", kInterfaceContactNames);

  const auto& l = p.sublist("Loading");
  LoadingSettings& lo = r.loading;
  lo.control = choice(l, "Control", kRunControlNames);
  lo.selfWeight = l.get<bool>("Self-Weight");
  lo.plateWidth = l.get<double>("Plate Width");
  lo.cmodGaugeLength = l.get<double>("CMOD Gauge Length");
  lo.gaugeLength = l.get<double>("Gauge Length");
  lo.gaugeCount = l.get<int>("Gauge Count");
  lo.initialIncrement = l.get<double>("Initial Increment");
  lo.minimumIncrement = l.get<double>("Minimum Increment");
  lo.maximumIncrement = l.get<double>("Maximum Increment");
  lo.fastIterations = l.get<int>("Fast Iterations");
  lo.damageIncrementTarget = l.get<double>("Damage Increment Target");
  lo.dissipationControl = choice(l, "Dissipation Control", kDissipationControlNames);
  lo.controlFallback = l.get<bool>("Control Fallback");
  lo.stopFraction = l.get<double>("Stop Fraction");
  lo.maximumControl = l.get<double>("Maximum Control");
  lo.maximumSteps = l.get<int>("Maximum Steps");

  const auto& s = p.sublist("Solver");
  LinearSolverSettings& lin = r.solver.linear;
  PathSettings& path = r.solver.path;
  path.energyReleaseLoadChange = l.get<double>("Energy Release Load Change");
  path.energyReleaseSecantRatio = l.get<double>("Energy Release Secant Ratio");
  lin.choice = choice(s, "Linear Solver", kLinearSolverNames);
  lin.tolerance = s.get<double>("Linear Tolerance");
  lin.maxIterations = s.get<int>("Linear Maximum Iterations");
  lin.reuseFactors = s.get<int>("Reuse Factors");
  lin.factorReuse = choice(s, "Factor Reuse", kFactorReuseNames);
  lin.factorizationCost = s.get<double>("Factorization Cost");
  lin.factorPrecision = choice(s, "Factor Precision", kFactorPrecisionNames);
  lin.borderedSolve = choice(s, "Bordered Solve", kBorderedSolveNames);
  lin.verbose = s.get<bool>("Verbose");
  path.linearForcing = s.get<double>("Linear Forcing");
  path.tolerance = s.get<double>("Tolerance");
  path.maxIterations = s.get<int>("Maximum Iterations");
  r.solver.balanceReference = choice(s, "Out-of-Balance Reference", kBalanceReferenceNames);
  path.maxDamageIncrement = s.get<double>("Maximum Damage Increment");
  r.solver.acceptDamageAtMinimum = s.get<bool>("Accept Damage At Minimum Increment");
  r.solver.stallAcceptanceAtMinimum = s.get<double>("Accept Stall At Minimum Increment");
  path.stiffness = choice(s, "Stiffness", kStiffnessNames);
  path.tangentIterations = s.get<int>("Tangent Iterations");
  path.stagnationIterations = s.get<int>("Stagnation Iterations");
  path.tangentCheckIteration = s.get<int>("Tangent Check Iteration");
  path.tangentStallIterations = s.get<int>("Tangent Stall Iterations");
  path.stallRescue = s.get<bool>("Tangent Stall Rescue");
  path.unloadingChecks = s.get<int>("Unloading Checks");
  path.stallAcceptanceFactor = s.get<double>("Stall Acceptance Factor");
  path.lineSearch = choice(s, "Line Search", kLineSearchNames);
  path.verbose = s.get<bool>("Verbose");

  const auto& o = p.sublist("Output");
  r.output.stateInterval = o.get<int>("State Interval");
  r.output.checkpointInterval = o.get<int>("Checkpoint Interval");
  r.output.traceCutBacks = o.get<bool>("Trace Cut-Backs");
  r.output.peakState = o.get<bool>("Peak State");

  const auto& rf = p.sublist("Random Field");
  const std::string library = rf.get<std::string>("Library File");
  in.field.libraryFile = library == "none" ? std::string() : library;
  in.field.realization = rf.get<int>("Realization");
  const auto offset = rf.get<Teuchos::Array<double>>("Offset");
  for (int d = 0; d < 3; ++d) in.field.offset[static_cast<std::size_t>(d)] = offset[static_cast<std::size_t>(d)];
  in.field.normalizeVariance = rf.get<bool>("Normalize Variance");
  if (!in.field.libraryFile.empty()) {
    const FacetFieldSpec field = in.field;
    const std::string key = root + "/Random Field";
    r.contactMultipliers = [field, key](const core::MesoStructure& band) { return facetMultipliers(field, band, key); };
  }
  try {
    r.validate();
  } catch (const SettingError& e) {
    throw asInputError(e, root);
  }
  return in;
}

}  // namespace mesofrac::run
