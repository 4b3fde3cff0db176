#include "mesofrac/coupling/fracture_analysis.hpp"

#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

#include "band_edge_check.hpp"
#include "beam_instruments.hpp"
#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/core/stopwatch.hpp"
#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/choice_names.hpp"
#include "mesofrac/coupling/coupled_beam_model.hpp"
#include "mesofrac/coupling/dof_layout.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/coupling/linear_system.hpp"
#include "mesofrac/coupling/path_following.hpp"
#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/coupling/step_size_rule.hpp"

namespace mesofrac::coupling {

namespace {

std::string percent(double share) { return std::to_string(std::lround(100 * share)); }

// The settings with what "automatic" means for this run filled in.
FractureRunSettings resolved(FractureRunSettings s) {
  s.validate();
  // Free interface rotations allow one interface particle per FE node only.
  if (s.finiteElements.interfaceRotations == InterfaceRotations::Free && s.mesoStructure.interfaceSubdivision == 0)
    s.mesoStructure.interfaceSubdivision = 1;
  return s;
}

std::unique_ptr<FractureModel> fractureModel(const CoupledBeamModel& elastic, const FractureRunSettings& s,
                                             const std::vector<double>& multipliers) {
  try {
    return std::make_unique<FractureModel>(elastic, s.material.cslParameters(), multipliers, s.finiteElements.interfaceContacts);
  } catch (const std::invalid_argument& e) {
    throw SettingError("Material/Tensile Fracture Energy", settingNumberText(s.material.tensileFractureEnergy),
                       std::string("too small for the contacts: ") + e.what());
  }
}

int rankCount(MPI_Comm c) {
  int n = 1;
  MPI_Comm_size(c, &n);
  return n;
}

}  // namespace

// The built model: meso-structure, coupled elastic model, contact laws, instruments, linear system
// and path following, every rank holding the same geometry and its part of the system.
struct FractureAnalysis::Model {
  Model(FractureRunSettings given, MPI_Comm c)
      : settings(resolved(std::move(given))),
        comm(c),
        band(core::buildMesoStructure(settings.specimen, settings.mesoStructure)),
        mesh(core::buildBeamHexMesh(settings.specimen, band.placement, settings.finiteElements.elementSize,
                                    {settings.finiteElements.gradingRatio, settings.finiteElements.maximumElementSize})),
        elastic(band, mesh, settings.material.elasticConstants(), settings.finiteElements.youngModulus,
                settings.finiteElements.poissonRatio, settings.finiteElements.interfaceRotations,
                settings.finiteElements.incompatibleModes),
        multipliers(settings.contactMultipliers ? settings.contactMultipliers(band) : std::vector<double>()),
        model(fractureModel(elastic, settings, multipliers)),
        instruments(beamInstruments(settings.loading, band)),
        layout(*model, threePointBendSupports(elastic, mesh), {instruments.plate}, rankCount(c)),
        system(*model, layout, settings.solver.linear, c),
        edgeCheck(band, 0.5 * settings.mesoStructure.dMax) {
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

  // Committed state of every contact, on every rank (each contact counted on one rank).
  std::vector<double> gatherContactStates() const {
    std::vector<double> v = model->packCommittedStates(system.countedElements());
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, comm);
    return v;
  }

  // The saved state of the committed state: damage and dissipated energy per contact, particle
  // displacements, and the band-edge figures.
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

namespace {

// One run of the step loop over a built model: each phase of a step is a method, in the order a
// step goes through them (choose the gauge, attempt and cut back, record, judge the end, save and
// check the band edge, report, grow the increment, offer a checkpoint).
class StepLoop {
 public:
  StepLoop(FractureAnalysis::Model& m, FractureObserver& observer)
      : m_(m), s_(m.settings), path_(*m.path), stepSize_(*m.stepSize), observer_(observer) {}

  FractureRunResult run() {
    startResult();
    observer_.started(result_);
    const int firstStep = m_.resumeFrom ? resume() : startFresh();
    double previousControl = path_.state().control;
    for (int step = firstStep; stopped_.empty() && completed_.empty(); ++step) {
      int cutbacks = 0;
      const StepOutcome o = attempt(step, cutbacks);
      if (!stopped_.empty()) break;
      record(step, o, cutbacks);
      const HistoryRow& h = result_.history.back();
      const bool newPeak = h.load > result_.peakLoad;
      if (newPeak) {
        result_.peakLoad = h.load;
        result_.peakSeconds = h.seconds;
      }
      const bool postPeak = h.load < result_.peakLoad;
      const double controlChange = h.control - previousControl;
      previousControl = h.control;
      judgeTheEnd(step, h, postPeak);
      if (step % s_.output.stateInterval == 0 || !completed_.empty()) saveAndCheck(step, postPeak);
      else if (newPeak && s_.output.peakState) savePeakState();
      observer_.stepAccepted(result_, StepReport{o, cutbacks, stepSize_.energyRelease(), postPeak});
      stepSize_.grow(o.iterations, controlChange, damageRatio(o));
      if (postPeak) switchToEnergyRelease(step + 1, "past the peak");
      if (s_.output.checkpointInterval > 0 && step % s_.output.checkpointInterval == 0 && completed_.empty()) offerCheckpoint(step);
    }
    return finish();
  }

 private:
  void startResult() {
    result_ = m_.resultSoFar;
    result_.dofs = static_cast<long long>(m_.layout.equationCount());
    result_.particles = m_.band.generators.size();
    result_.contacts = m_.band.facets.size();
    result_.multipliers = m_.multipliers;
    result_.feNodes = m_.mesh.nodes.size() - m_.mesh.interfaceNodes[0].size() - m_.mesh.interfaceNodes[1].size();
    result_.feElements = m_.mesh.elements.size();
    result_.setupSeconds = m_.setupSeconds;
    result_.status = RunStatus::Running;
    result_.reason.clear();
  }

  // The checkpoint's state back in the model; the first step to run.
  int resume() {
    const FractureCheckpoint& c = *m_.resumeFrom;
    m_.model->unpackCommittedStates(c.contactStates);
    for (SavedState& s : result_.states) s.bandEdgeShare = m_.edgeCheck.edgeShare(s.dissipated);
    path_.restore(c.displacements, c.state, c.lastSolutions, c.lastIncrement);
    stepSize_.restore(c.stepSize);
    m_.system.restoreReusedFactors(c.factors);
    result_.peakLoad = c.peak;
    result_.peakSeconds = c.peakSeconds;
    secondsOffset_ = result_.history.empty() ? 0.0 : result_.history.back().seconds;
    return c.step + 1;
  }

  // Step 0: the self-weight (or the unloaded beam); the first step to run.
  int startFresh() {
    StepOutcome o;
    if (s_.loading.selfWeight) {
      o = path_.applySelfWeight();
      if (m_.system.heldMechanisms() > 0)
        observer_.message(std::to_string(m_.system.heldMechanisms()) +
                          " node(s) with a local mechanism (a singular 6x6 block: too few or aligned contacts) held along it");
      if (!o.converged) {
        stopped_ = "the self-weight step failed: " + o.failure;
        return 1;
      }
    } else {
      o.converged = true;
    }
    record(0, o, 0);
    observer_.stepAccepted(result_, StepReport{o, 0, false, false});
    saveState();
    return 1;
  }

  // The step's attempts: under the control (or energy release control), cut back after each failure
  // until one converges or the increment falls below its minimum (then stopped_ says why).
  StepOutcome attempt(int step, int& cutbacks) {
    chooseGauge();
    if (s_.solver.balanceReference == BalanceReference::LargestLoad) path_.setReferenceLoad(result_.peakLoad);
    while (true) {
      path_.setProgressCheck(cutbacks == 0);  // Solver/Tangent Check Iteration: the first attempt only
      StepOutcome o = advanceByIncrement();
      if (o.converged) return o;
      ++cutbacks;
      if (s_.output.traceCutBacks) observer_.message("step " + std::to_string(step) + " cut back: " + o.failure);
      if (cutbacks == 3 && switchToEnergyRelease(step, "the step under control failed 3 times")) continue;
      const StepSizeState failedAt = stepSize_.state();
      if (!stepSize_.cutBack(o.damageRefused ? damageRatio(o) : 0.0)) {
        stepSize_.restore(failedAt);  // the last resorts repeat the failed attempt, at the minimum increment
        if (o.damageRefused && s_.solver.acceptDamageAtMinimum) {
          const StepOutcome taken = retryWithoutDamageLimit(step);
          if (taken.converged) return taken;
        }
        if (!o.damageRefused && s_.solver.stallAcceptanceAtMinimum > 1) {
          const StepOutcome taken = retryAcceptingStall(step);
          if (taken.converged) return taken;
        }
        if (stepSize_.energyRelease() && s_.loading.controlFallback) {
          const StepOutcome taken = retryUnderControl(step, o);
          if (taken.converged) return taken;
          o.failure = taken.failure;
        }
        stopped_ = "step " + std::to_string(step) + " did not converge with " + stepSize_.minimumText() + ": " + o.failure;
        return o;
      }
    }
  }

  // One attempt with the step size rule's increment: of dissipation under energy release control, else of the control.
  StepOutcome advanceByIncrement() {
    return stepSize_.energyRelease() ? path_.advanceDissipation(stepSize_.increment())
                                     : path_.advance(path_.state().control + stepSize_.increment());
  }

  // The attempt at the minimum increment again, its damage growth not refused: the same equilibrium
  // (the same start and increment), which is one; only the limit's resolution is out of reach there.
  StepOutcome retryWithoutDamageLimit(int step) {
    path_.setDamageLimitWaived(true);
    const StepOutcome o = advanceByIncrement();
    path_.setDamageLimitWaived(false);
    if (o.converged) {
      char b[200];
      std::snprintf(b, sizeof b, "step %d taken at the minimum increment with a contact's damage growing by %.3g (limit %.3g)", step,
                    o.maxDamageIncrement, s_.solver.path.maxDamageIncrement);
      observer_.message(b);
    }
    return o;
  }

  // The attempt at the minimum increment again, a stall's best iterate within Solver/Accept Stall At
  // Minimum Increment times the tolerance taken (the same start and increment: the same iterations).
  StepOutcome retryAcceptingStall(int step) {
    path_.setStallAcceptance(s_.solver.stallAcceptanceAtMinimum);
    const StepOutcome o = advanceByIncrement();
    path_.setStallAcceptance(0);
    if (o.converged) {
      char b[200];
      std::snprintf(b, sizeof b, "step %d taken at the minimum increment at its best iterate, out-of-balance %.4g (tolerance %.3g)", step,
                    o.residual, s_.solver.path.tolerance);
      observer_.message(o.stallAccepted ? b : "step " + std::to_string(step) + " converged when repeated at the minimum increment");
    }
    return o;
  }

  // The step under the control instead of energy release control (Loading/Control Fallback), from the
  // control's change in the last step, cut back as usual (and at the minimum, a damage jump taken as with
  // Solver/Accept Damage At Minimum Increment); on failure the energy release state is back.
  // Not while the control variable falls (a snap-back in it: the control cannot follow).
  StepOutcome retryUnderControl(int step, const StepOutcome& failed) {
    const std::string control = choiceName(kRunControlNames, s_.loading.control) + " control";
    const double change = lastControlChange();
    if (!(change > 0)) {
      char b[160];
      std::snprintf(b, sizeof b, "; not tried under %s: its variable changed by %.3g %s in the last step, which that control cannot follow",
                    control.c_str(), change, s_.loading.control == RunControl::Load ? "N" : "m");
      StepOutcome notTried = failed;  // the stop message says why the fallback did not help
      notTried.failure += b;
      return notTried;
    }
    const StepSizeState energyRelease = stepSize_.state();
    stepSize_.fallBackToControl(change);
    StepOutcome o;
    StepSizeState tried;
    do {
      tried = stepSize_.state();
      o = advanceByIncrement();
    } while (!o.converged && stepSize_.cutBack(o.damageRefused ? damageRatio(o) : 0.0));
    if (!o.converged && o.damageRefused && s_.solver.acceptDamageAtMinimum) {
      stepSize_.restore(tried);  // the attempt at the minimum again, as under energy release control
      o = retryWithoutDamageLimit(step);
    }
    if (!o.converged) {
      stepSize_.restore(energyRelease);
      StepOutcome both = failed;  // the stop message says why each way failed
      both.failure += "; under " + control + " down to its minimum increment too: " + o.failure;
      return both;
    }
    char increment[32];
    std::snprintf(increment, sizeof increment, "%.4g", stepSize_.increment());
    observer_.message("step " + std::to_string(step) + " taken under " + control + " (increment " + increment +
                      "): under energy release control it did not converge at the minimum: " + failed.failure);
    return o;
  }

  // The last step's change of the control variable that controls this one (the active gauge's, if gauges).
  double lastControlChange() const {
    const std::vector<HistoryRow>& h = result_.history;
    if (h.size() < 2) return 0;
    const HistoryRow &before = h[h.size() - 2], &last = h.back();
    if (!m_.instruments.gauges.empty() && activeGauge_ < last.gauges.size() && activeGauge_ < before.gauges.size())
      return last.gauges[activeGauge_] - before.gauges[activeGauge_];
    return last.control - before.control;
  }

  // The gauge with the largest opening in the committed state controls the next step.
  void chooseGauge() {
    const std::vector<LinearFunctional>& gauges = m_.instruments.gauges;
    if (gauges.empty()) return;
    std::size_t best = 0;
    for (std::size_t g = 1; g < gauges.size(); ++g)
      if (gauges[g](path_.displacements()) > gauges[best](path_.displacements())) best = g;
    activeGauge_ = best;
    path_.setControl(gauges[best]);
  }

  double damageRatio(const StepOutcome& o) const { return o.maxDamageIncrement / s_.solver.path.maxDamageIncrement; }

  bool switchToEnergyRelease(int step, const char* why) {
    if (!stepSize_.switchToEnergyRelease(path_.lastIncrement().dissipation)) return false;
    char b[160];
    std::snprintf(b, sizeof b, "step %d on under energy release control (%s), first increment %.4g mJ", step, why, 1e3 * stepSize_.increment());
    observer_.message(b);
    return true;
  }

  void record(int step, const StepOutcome& o, int cutbacks) {
    const StepState& st = path_.state();
    const Eigen::VectorXd& q = path_.displacements();
    HistoryRow h;
    h.step = step;
    h.control = st.control;
    h.load = st.lambda;
    h.cmod = m_.instruments.cmod(q);
    for (const auto& g : m_.instruments.gauges) h.gauges.push_back(g(q));
    if (!m_.instruments.gauges.empty()) h.activeGauge = step == 0 ? -1 : static_cast<int>(activeGauge_);
    h.deflection = m_.deflection(q);
    h.iterations = o.iterations;
    h.linearIterations = o.linearIterations;
    h.cutbacks = cutbacks;
    h.dissipationControl = stepSize_.energyRelease();
    h.factorizations = static_cast<int>(m_.system.factorizations() - factorizationsRecorded_);
    factorizationsRecorded_ = m_.system.factorizations();
    h.residual = o.residual;
    h.externalWork = st.externalWork;
    h.elasticEnergy = st.energy.elastic;
    h.dissipatedEnergy = st.energy.dissipated;
    h.seconds = secondsOffset_ + m_.setupSeconds + clock_.seconds();
    result_.history.push_back(h);
  }

  // The stop criteria: below the stop fraction of the peak after it, the control's limit, the step limit.
  void judgeTheEnd(int step, const HistoryRow& h, bool postPeak) {
    const LoadingSettings& l = s_.loading;
    if (postPeak && h.load < l.stopFraction * result_.peakLoad) {
      char b[96];
      std::snprintf(b, sizeof b, "the load fell below %g %% of its maximum", 100 * l.stopFraction);
      completed_ = b;
    } else if (h.control >= l.maximumControl) completed_ = "the control variable reached Loading/Maximum Control";
    else if (step >= l.maximumSteps) completed_ = "Loading/Maximum Steps reached";
  }

  void saveState() {
    SavedState s = m_.gatherState();
    s.step = result_.history.back().step;
    s.load = result_.history.back().load;
    s.cmod = result_.history.back().cmod;
    if (!result_.states.empty() && result_.states.back().step == s.step) return;
    result_.states.push_back(std::move(s));
    observer_.stateSaved(result_);
  }

  // The state of a new largest load; the one saved before only for being the largest then (not at
  // the interval, not step 0) gives way, so the saved states hold the peak's and no more. Decided by
  // the step numbers alone, so a resumed run replaces the same states as an uninterrupted one.
  void savePeakState() {
    std::vector<SavedState>& states = result_.states;
    if (!states.empty() && states.back().step != 0 && states.back().step % s_.output.stateInterval != 0) states.pop_back();
    saveState();
  }

  // Saves the state and warns once when the fracture reached the band edge or elastic interface
  // contacts hold a crack: from there on the results are not those of the beam.
  void saveAndCheck(int step, bool postPeak) {
    saveState();
    const SavedState& saved = result_.states.back();
    if (holdsCrack(saved) && heldWarningStep_ < 0) {
      heldWarningStep_ = step;
      warn("at step " + std::to_string(step) + " the interface contacts, kept elastic (Finite Elements/Interface Contacts: " +
           "Elastic), would have dissipated " + percent(saved.heldInterfaceShare) + " % of the energy under their law (" +
           std::to_string(saved.heldInterfaceContacts) + " of them past a damage of " + settingNumberText(kHeldDamage) +
           "): a crack reached the band edge and is held there, and from here on the results are not those of the beam "
           "(widen Specimen/Band Width)");
    }
    if (postPeak && saved.bandEdgeShare > BandEdgeCheck::kWarningShare && edgeWarningStep_ < 0) {
      edgeWarningStep_ = step;
      warn("at step " + std::to_string(step) + " " + percent(saved.bandEdgeShare) +
           " % of the dissipated energy lies within d_max/2 of the band's edges: the fracture reached the FE interface, "
           "and from here on the results are not those of the beam (widen Specimen/Band Width)");
    }
  }

  void offerCheckpoint(int step) {
    FractureCheckpoint c;
    c.step = step;
    c.stepSize = stepSize_.state();
    c.peak = result_.peakLoad;
    c.peakSeconds = result_.peakSeconds;
    c.state = path_.state();
    c.displacements = path_.displacements();
    c.lastSolutions = path_.lastSolutions();
    c.lastIncrement = path_.lastIncrement();
    c.contactStates = m_.gatherContactStates();
    c.factors = m_.system.reusedFactors();  // a run resumed here factorizes the same values
    result_.reason = "checkpoint after step " + std::to_string(step);
    observer_.checkpointDue(result_, c);
  }

  FractureRunResult finish() {
    if (!result_.history.empty()) saveState();
    result_.runSeconds = clock_.seconds();
    result_.status = stopped_.empty() ? RunStatus::Completed : RunStatus::Stopped;
    result_.reason = stopped_.empty() ? completed_ : stopped_;
    const LinearSystem& system = m_.system;
    result_.solver = {system.factorizations(), system.krylovIterations(), system.factorizationSeconds(), system.krylovSeconds(),
                      system.factorizationCost(), path_.unloadingResolves(), system.heldMechanisms()};
    if (!result_.states.empty()) {
      const SavedState& last = result_.states.back();
      if (last.bandEdgeShare > BandEdgeCheck::kWarningShare)
        warn(percent(last.bandEdgeShare) + " % of the dissipated energy lies within d_max/2 of the band's edges (the FE interface)" +
             (edgeWarningStep_ >= 0 ? ", past the peak from step " + std::to_string(edgeWarningStep_) + " on" : std::string()) +
             ": not the fracture of the beam; widen Specimen/Band Width");
      if (holdsCrack(last))
        warn("the elastic interface contacts would have dissipated " + percent(last.heldInterfaceShare) +
             " % of the energy at the end under their law (" + std::to_string(last.heldInterfaceContacts) + " of them past a damage of " +
             settingNumberText(kHeldDamage) + "): they hold a crack; not the fracture of the beam; widen Specimen/Band Width");
    }
    observer_.finished(result_);
    return result_;
  }

  void warn(const std::string& text) { observer_.message("warning: " + text); }

  FractureAnalysis::Model& m_;
  const FractureRunSettings& s_;
  PathFollowing& path_;
  StepSizeRule& stepSize_;
  FractureObserver& observer_;
  FractureRunResult result_;
  const core::Stopwatch clock_;
  double secondsOffset_ = 0;  // a resumed run continues the clock of the checkpoint
  long long factorizationsRecorded_ = 0;
  std::size_t activeGauge_ = 0;
  int edgeWarningStep_ = -1;  // the saved state past the peak where the band-edge share first exceeded the warning level
  int heldWarningStep_ = -1;  // the saved state where elastic interface contacts first held a crack
  std::string stopped_;       // why the run could not go on
  std::string completed_;     // why it ended
};

}  // namespace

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
  if (c.contactStates.size() != n * m.model->contactCount() || static_cast<long long>(c.displacements.size()) != static_cast<long long>(m.layout.equationCount()))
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

FractureRunResult FractureAnalysis::run(FractureObserver* observer) {
  FractureObserver none;
  StepLoop loop(*m_, observer ? *observer : none);
  return loop.run();
}

std::string FractureRunResult::statusText() const {
  const char* word = status == RunStatus::Completed ? "completed: " : status == RunStatus::Stopped ? "stopped: " : "running: ";
  return word + reason;
}

}  // namespace mesofrac::coupling
