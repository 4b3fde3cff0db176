#include "mesofrac/coupling/fracture_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "band_edge_check.hpp"
#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/core/stopwatch.hpp"
#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/dof_layout.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"
#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/coupling/step_size_rule.hpp"

namespace mesofrac::coupling {

namespace {

// An elastic interface contact that the CSL law would have damaged this far is cracked, held by it.
constexpr double kHeldDamage = 0.9;

// Elastic interface contacts hold a crack: one of them at least is cracked under its law, and they
// would have dissipated more than the warning share of the energy (either alone is common before
// the peak: the first damage, or one overstrained contact next to a crack at mid-span).
bool holdsCrack(const SavedState& s) {
  return s.heldInterfaceContacts > 0 && s.heldInterfaceShare > BandEdgeCheck::kWarningShare;
}

std::string number(double value) {
  char b[32];
  std::snprintf(b, sizeof b, "%.12g", value);
  return b;
}

// The settings with what "automatic" means for this run filled in.
FractureRunSettings resolved(FractureRunSettings s) {
  s.validate();
  // Free interface rotations allow one interface particle per FE node only.
  if (s.finiteElements.interfaceRotations == InterfaceRotations::Free && s.mesoStructure.interfaceSubdivision == 0)
    s.mesoStructure.interfaceSubdivision = 1;
  return s;
}

// The measuring and loading pieces of the beam, each error named by its setting.
struct BeamInstruments {
  RigidMaster plate;
  // The crack-mouth gauge; on an unnotched beam the same finite-base gauge across mid-span (the
  // elongation of the bottom face over CMOD Gauge Length), as the experiment's gauge.
  LinearFunctional cmod;
  std::vector<LinearFunctional> gauges;  // Gauge control: adjacent gauges centred at mid-span
};

BeamInstruments beamInstruments(const LoadingSettings& l, const core::MesoStructure& band) {
  BeamInstruments b;
  try {
    b.plate = loadingPlate(band, 0.5 * l.plateWidth);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Loading/Plate Width", number(l.plateWidth), e.what());
  }
  try {
    b.cmod = bottomOpeningGauge(band, 0.0, 0.5 * l.cmodGaugeLength);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Loading/CMOD Gauge Length", number(l.cmodGaugeLength), e.what());
  }
  if (l.control != RunControl::Gauge) return b;
  for (int g = 0; g < l.gaugeCount; ++g) {
    const double centre = (g - 0.5 * (l.gaugeCount - 1)) * l.gaugeLength;
    try {
      b.gauges.push_back(bottomOpeningGauge(band, centre, 0.5 * l.gaugeLength));
    } catch (const std::invalid_argument& e) {
      throw SettingError("Loading/Gauge Length", number(l.gaugeLength), e.what());
    }
  }
  return b;
}

std::unique_ptr<FractureModel> fractureModel(const CoupledBeamModel& elastic, const FractureRunSettings& s,
                                             const std::vector<double>& multipliers) {
  try {
    return std::make_unique<FractureModel>(elastic, s.material.cslParameters(), multipliers, s.finiteElements.interfaceContacts);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Material/Tensile Fracture Energy", number(s.material.tensileFractureEnergy),
                       std::string("too small for the contacts: ") + e.what());
  }
}

// Observes nothing: run() without an observer.
FractureObserver& silent() {
  static FractureObserver none;
  return none;
}

}  // namespace

struct FractureAnalysis::Model {
  Model(FractureRunSettings given, MPI_Comm c)
      : settings(resolved(std::move(given))),
        comm(c),
        band(core::buildMesoStructure(settings.specimen, settings.mesoStructure)),
        mesh(core::buildBeamHexMesh(settings.specimen, band.placement, settings.finiteElements.elementSize)),
        elastic(band, mesh, settings.material.elasticConstants(), settings.finiteElements.youngModulus,
                settings.finiteElements.poissonRatio, settings.finiteElements.interfaceRotations),
        multipliers(settings.contactMultipliers ? settings.contactMultipliers(band) : std::vector<double>()),
        model(fractureModel(elastic, settings, multipliers)),
        instruments(beamInstruments(settings.loading, band)),
        layout(*model, threePointBendSupports(elastic, mesh), {instruments.plate}, ranks(c)),
        system(*model, layout, settings.solver.linear, c),
        edgeCheck(band, 0.5 * settings.mesoStructure.dMax) {
    MPI_Comm_rank(comm, &rank);
    const Eigen::Index plateDof = 6 * static_cast<Eigen::Index>(layout.masterNode(0)) + 1;
    Eigen::VectorXd fRef = Eigen::VectorXd::Zero(layout.equationCount());
    fRef[plateDof] = -1;  // a unit load downwards on the plate: lambda is the load P in N
    deflection = LinearFunctional{{{plateDof, -1.0}}};
    const Eigen::VectorXd gravity = layout.pad(selfWeight(*model, settings.material.density));
    const RunControl control = settings.loading.control;
    const LinearFunctional& initial = control == RunControl::Cmod    ? instruments.cmod
                                      : control == RunControl::Gauge ? instruments.gauges[instruments.gauges.size() / 2]
                                                                     : deflection;
    path = std::make_unique<PathFollowing>(*model, system, fRef, gravity,
                                           control == RunControl::Load ? ControlKind::Load : ControlKind::Functional, initial,
                                           settings.solver.path, comm);
    const LoadingSettings& l = settings.loading;
    stepSize = std::make_unique<StepSizeRule>(l.initialIncrement, l.minimumIncrement, l.maximumIncrement, l.fastIterations,
                                              l.dissipationControl == DissipationControl::AfterPeak, l.damageIncrementTarget);
  }
  static int ranks(MPI_Comm c) {
    int n = 1;
    MPI_Comm_size(c, &n);
    return n;
  }

  // Committed state of every contact, on every rank (each contact counted on one rank).
  std::vector<double> gatherContactStates() const {
    std::vector<double> v = model->packCommittedStates(system.countedElements());
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm);
    return v;
  }

  // The saved state (damage and dissipated energy per contact) of the committed state.
  SavedState gatherState() const {
    const std::vector<double> states = gatherContactStates();
    constexpr int n = FractureModel::kPackedStateSize;
    SavedState s;
    double heldEnergy = 0;  // what the elastic interface contacts would have dissipated under their law
    const auto& contacts = elastic.discrete().contacts();
    for (std::size_t k = 0; k < model->contactCount(); ++k) {
      s.damage.push_back(states[n * k]);
      s.dissipated.push_back(states[n * k + 3] * contacts[k].kinematics.area());
      if (!model->staysElastic(k)) continue;
      const double* strain = states.data() + n * k + 4;
      const core::CslState law = model->stateUnderLaw(k, Eigen::Vector3d(strain[0], strain[1], strain[2]));
      heldEnergy += law.dissipated * contacts[k].kinematics.area();
      if (law.damage >= kHeldDamage) ++s.heldInterfaceContacts;
    }
    double dissipated = heldEnergy;
    for (double e : s.dissipated) dissipated += e;
    s.heldInterfaceShare = dissipated > 0 ? heldEnergy / dissipated : 0;
    const Eigen::VectorXd withRotations = elastic.withInterfaceKinematics(path->displacements());
    s.displacements.assign(withRotations.data(), withRotations.data() + 6 * band.generators.size());
    s.bandEdgeShare = edgeCheck.edgeShare(s.dissipated);
    return s;
  }

  const FractureRunSettings settings;
  MPI_Comm comm;
  int rank = 0;
  const core::MesoStructure band;
  const core::BeamHexMesh mesh;
  const CoupledBeamModel elastic;
  const std::vector<double> multipliers;
  std::unique_ptr<FractureModel> model;
  const BeamInstruments instruments;
  const DofLayout layout;
  LinearSystem system;
  const BandEdgeCheck edgeCheck;
  LinearFunctional deflection;
  std::unique_ptr<PathFollowing> path;
  std::unique_ptr<StepSizeRule> stepSize;
  double setupSeconds = 0;
  std::optional<FractureCheckpoint> resumeFrom;
  FractureRunResult resultSoFar;
};

FractureAnalysis::FractureAnalysis(FractureRunSettings settings, MPI_Comm comm) {
  const core::Stopwatch setup;
  m_ = std::make_unique<Model>(std::move(settings), comm);
  m_->setupSeconds = setup.seconds();
}

FractureAnalysis::~FractureAnalysis() = default;

const FractureRunSettings& FractureAnalysis::settings() const { return m_->settings; }
const core::MesoStructure& FractureAnalysis::band() const { return m_->band; }

void FractureAnalysis::resume(const FractureCheckpoint& c, FractureRunResult resultSoFar) {
  Model& m = *m_;
  constexpr int n = FractureModel::kPackedStateSize;
  if (c.contactStates.size() != n * m.model->contactCount() || static_cast<std::size_t>(c.displacements.size()) != m.layout.equationCount())
    throw std::invalid_argument("does not match the model of its input: it holds " + std::to_string(c.contactStates.size() / n) +
                                " contacts and " + std::to_string(c.displacements.size()) + " equations, the model built now " +
                                std::to_string(m.model->contactCount()) + " and " + std::to_string(m.layout.equationCount()) +
                                " (a model default changed since it was written: resume it with the mesofrac that wrote it)");
  std::size_t damagedElastic = 0;
  for (std::size_t k = 0; k < m.model->contactCount(); ++k)
    if (m.model->staysElastic(k) && c.contactStates[n * k] > 0) ++damagedElastic;
  if (damagedElastic > 0)
    throw SettingError("Finite Elements/Interface Contacts", "'Elastic'",
                       "the checkpoint has damage on " + std::to_string(damagedElastic) +
                           " interface contacts, which these settings keep elastic: it was not written with them "
                           "(its interface contacts could damage, 'Damaging')");
  m.resumeFrom = c;
  m.resultSoFar = std::move(resultSoFar);
}

FractureRunResult FractureAnalysis::run(FractureObserver* observerOrNull) {
  Model& m = *m_;
  FractureObserver& observer = observerOrNull ? *observerOrNull : silent();
  const FractureRunSettings& settings = m.settings;
  const LoadingSettings& loading = settings.loading;
  FractureModel& model = *m.model;
  LinearSystem& system = m.system;
  PathFollowing& path = *m.path;
  StepSizeRule& stepSize = *m.stepSize;
  const LinearFunctional& cmod = m.instruments.cmod;
  const std::vector<LinearFunctional>& gauges = m.instruments.gauges;

  FractureRunResult result = m.resultSoFar;
  result.dofs = static_cast<long long>(m.layout.equationCount());
  result.particles = m.band.generators.size();
  result.contacts = m.band.facets.size();
  result.multipliers = m.multipliers;
  result.feNodes = m.mesh.nodes.size() - m.mesh.interfaceNodes[0].size() - m.mesh.interfaceNodes[1].size();
  result.feElements = m.mesh.elements.size();
  result.setupSeconds = m.setupSeconds;
  result.status = RunStatus::Running;
  result.reason.clear();

  // The gauge with the largest opening in the committed state controls the next step.
  std::size_t activeGauge = gauges.size() / 2;
  auto chooseGauge = [&]() {
    if (gauges.empty()) return;
    std::size_t best = 0;
    for (std::size_t g = 1; g < gauges.size(); ++g)
      if (gauges[g](path.displacements()) > gauges[best](path.displacements())) best = g;
    activeGauge = best;
    path.setControl(gauges[best]);
  };

  const core::Stopwatch runClock;
  double secondsOffset = 0;  // a resumed run continues the clock of the checkpoint
  const auto damageRatio = [&](const StepOutcome& o) { return o.maxDamageIncrement / settings.solver.path.maxDamageIncrement; };
  long long factorizationsRecorded = 0;
  auto record = [&](int step, const StepOutcome& o, int cutbacks) {
    const auto& st = path.state();
    HistoryRow h;
    h.step = step;
    h.control = st.control;
    h.load = st.lambda;
    h.cmod = cmod(path.displacements());
    for (const auto& g : gauges) h.gauges.push_back(g(path.displacements()));
    if (!gauges.empty()) h.activeGauge = step == 0 ? -1 : static_cast<int>(activeGauge);
    h.deflection = m.deflection(path.displacements());
    h.iterations = o.iterations;
    h.linearIterations = o.linearIterations;
    h.cutbacks = cutbacks;
    h.dissipationControl = stepSize.energyRelease();
    h.factorizations = static_cast<int>(system.factorizations() - factorizationsRecorded);
    factorizationsRecorded = system.factorizations();
    h.residual = o.residual;
    h.externalWork = st.externalWork;
    h.elasticEnergy = st.energy.elastic;
    h.dissipatedEnergy = st.energy.dissipated;
    h.seconds = secondsOffset + m.setupSeconds + runClock.seconds();
    result.history.push_back(h);
  };
  auto saveState = [&]() {
    SavedState s = m.gatherState();
    s.step = result.history.back().step;
    s.load = result.history.back().load;
    s.cmod = result.history.back().cmod;
    if (!result.states.empty() && result.states.back().step == s.step) return;
    result.states.push_back(std::move(s));
    observer.stateSaved(result);
  };
  auto warn = [&](const std::string& text) { observer.message("warning: " + text); };

  int edgeWarningStep = -1;  // the saved state past the peak where the band-edge share first exceeded the warning level
  int heldWarningStep = -1;  // the saved state where elastic interface contacts first held a crack
  std::string stopped;       // why the run could not go on
  std::string completed;
  int firstStep = 1;
  observer.started(result);
  if (m.resumeFrom) {
    const FractureCheckpoint& c = *m.resumeFrom;
    model.unpackCommittedStates(c.contactStates);
    for (SavedState& s : result.states) s.bandEdgeShare = m.edgeCheck.edgeShare(s.dissipated);
    path.restore(c.displacements, c.state, c.lastSolutions, c.lastIncrement);
    stepSize.restore(c.stepSize);
    result.peakLoad = c.peak;
    result.peakSeconds = c.peakSeconds;
    secondsOffset = result.history.empty() ? 0.0 : result.history.back().seconds;
    firstStep = c.step + 1;
  } else if (loading.selfWeight) {
    const StepOutcome o = path.applySelfWeight();
    if (!o.converged) stopped = "the self-weight step failed: " + o.failure;
    else {
      record(0, o, 0);
      observer.stepAccepted(result, StepReport{o, 0, false, false});
    }
    if (system.heldMechanisms() > 0)
      observer.message(std::to_string(system.heldMechanisms()) +
                       " node(s) with a local mechanism (a singular 6x6 block: too few or aligned contacts) held along it");
  } else {
    StepOutcome none;
    none.converged = true;
    record(0, none, 0);
    observer.stepAccepted(result, StepReport{none, 0, false, false});
  }
  if (stopped.empty() && !m.resumeFrom) saveState();
  double previousControl = path.state().control;
  auto switchToEnergyRelease = [&](int step, const char* why) {
    if (!stepSize.switchToEnergyRelease(path.lastIncrement().dissipation)) return false;
    char b[160];
    std::snprintf(b, sizeof b, "step %d on under energy release control (%s), first increment %.4g mJ", step, why, 1e3 * stepSize.increment());
    observer.message(b);
    return true;
  };
  for (int step = firstStep; stopped.empty() && completed.empty(); ++step) {
    int cutbacks = 0;
    StepOutcome o;
    chooseGauge();
    if (settings.solver.balanceReference == BalanceReference::LargestLoad) path.setReferenceLoad(result.peakLoad);
    while (true) {
      o = stepSize.energyRelease() ? path.advanceDissipation(stepSize.increment())
                                   : path.advance(path.state().control + stepSize.increment());
      if (o.converged) break;
      ++cutbacks;
      if (settings.output.traceCutBacks) observer.message("step " + std::to_string(step) + " cut back: " + o.failure);
      if (cutbacks == 3 && switchToEnergyRelease(step, "the step under control failed 3 times")) continue;
      if (!stepSize.cutBack(o.damageRefused ? damageRatio(o) : 0.0)) {
        stopped = "step " + std::to_string(step) + " did not converge with " + stepSize.minimumText() + ": " + o.failure;
        break;
      }
    }
    if (!stopped.empty()) break;
    record(step, o, cutbacks);
    const HistoryRow& h = result.history.back();
    if (h.load > result.peakLoad) {
      result.peakLoad = h.load;
      result.peakSeconds = h.seconds;
    }
    const bool postPeak = h.load < result.peakLoad;
    const double controlChange = h.control - previousControl;
    previousControl = h.control;
    if (postPeak && h.load < loading.stopFraction * result.peakLoad) {
      char b[96];
      std::snprintf(b, sizeof b, "the load fell below %g %% of its maximum", 100 * loading.stopFraction);
      completed = b;
    } else if (h.control >= loading.maximumControl) completed = "the control variable reached Loading/Maximum Control";
    else if (step >= loading.maximumSteps) completed = "Loading/Maximum Steps reached";
    if (step % settings.output.stateInterval == 0 || !completed.empty()) {
      saveState();
      const SavedState& saved = result.states.back();
      if (holdsCrack(saved) && heldWarningStep < 0) {
        heldWarningStep = step;
        warn("at step " + std::to_string(step) + " the interface contacts, kept elastic (Finite Elements/Interface Contacts: " +
             "Elastic), would have dissipated " + std::to_string(std::lround(100 * saved.heldInterfaceShare)) +
             " % of the energy under their law (" + std::to_string(saved.heldInterfaceContacts) + " of them past a damage of " +
             number(kHeldDamage) + "): a crack reached the band edge and is held there, and from here on the results " +
             "are not those of the beam (widen Specimen/Band Width)");
      }
      if (postPeak && saved.bandEdgeShare > BandEdgeCheck::kWarningShare && edgeWarningStep < 0) {
        edgeWarningStep = step;
        warn("at step " + std::to_string(step) + " " + std::to_string(std::lround(100 * saved.bandEdgeShare)) +
             " % of the dissipated energy lies within d_max/2 of the band's edges: the fracture reached the FE interface, "
             "and from here on the results are not those of the beam (widen Specimen/Band Width)");
      }
    }
    observer.stepAccepted(result, StepReport{o, cutbacks, stepSize.energyRelease(), postPeak});
    stepSize.grow(o.iterations, controlChange, damageRatio(o));
    if (postPeak) switchToEnergyRelease(step + 1, "past the peak");
    if (settings.output.checkpointInterval > 0 && step % settings.output.checkpointInterval == 0 && completed.empty()) {
      FractureCheckpoint c;
      c.step = step;
      c.stepSize = stepSize.state();
      c.peak = result.peakLoad;
      c.peakSeconds = result.peakSeconds;
      c.state = path.state();
      c.displacements = path.displacements();
      c.lastSolutions = path.lastSolutions();
      c.lastIncrement = path.lastIncrement();
      c.contactStates = m.gatherContactStates();
      system.renewFactors();  // a run resumed here starts without factors
      result.reason = "checkpoint after step " + std::to_string(step);
      observer.checkpointDue(result, c);
    }
  }
  if (!result.history.empty()) saveState();
  result.runSeconds = runClock.seconds();
  result.status = stopped.empty() ? RunStatus::Completed : RunStatus::Stopped;
  result.reason = stopped.empty() ? completed : stopped;
  result.solver.factorizations = system.factorizations();
  result.solver.factorizationSeconds = system.factorizationSeconds();
  result.solver.krylovIterations = system.krylovIterations();
  result.solver.krylovSeconds = system.krylovSeconds();
  result.solver.factorizationCost = system.factorizationCost();
  result.solver.unloadingResolves = path.unloadingResolves();
  result.solver.heldMechanisms = system.heldMechanisms();
  if (!result.states.empty() && result.states.back().bandEdgeShare > BandEdgeCheck::kWarningShare)
    warn(std::to_string(std::lround(100 * result.states.back().bandEdgeShare)) +
         " % of the dissipated energy lies within d_max/2 of the band's edges (the FE interface)" +
         (edgeWarningStep >= 0 ? ", past the peak from step " + std::to_string(edgeWarningStep) + " on" : std::string()) +
         ": not the fracture of the beam; widen Specimen/Band Width");
  if (!result.states.empty() && holdsCrack(result.states.back()))
    warn("the elastic interface contacts would have dissipated " + std::to_string(std::lround(100 * result.states.back().heldInterfaceShare)) +
         " % of the energy at the end under their law (" + std::to_string(result.states.back().heldInterfaceContacts) +
         " of them past a damage of " + number(kHeldDamage) + "): they hold a crack; not the fracture of the beam; widen Specimen/Band Width");
  observer.finished(result);
  return result;
}

std::string FractureRunResult::statusText() const {
  const char* word = status == RunStatus::Completed ? "completed: " : status == RunStatus::Stopped ? "stopped: " : "running: ";
  return word + reason;
}

}  // namespace mesofrac::coupling
