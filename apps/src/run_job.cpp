#include "run_job.hpp"

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>

#include "mesofrac/core/beam_hex_mesh.hpp"
#include "mesofrac/coupling/beam_loading.hpp"
#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/input/schema.hpp"
#include "output_files.hpp"
#include "band_edge_check.hpp"
#include "remaining_time.hpp"
#include "run_checkpoint.hpp"
#include "run_result.hpp"
#include "step_size_rule.hpp"

namespace mesofrac::app {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// Committed state and strain of every contact, on every rank (each contact counted on one rank).
std::vector<double> gatherContactStates(const coupling::FractureModel& model, const coupling::LinearSystem& system,
                                        const MpiContext& mpi) {
  std::vector<double> v(kContactStateSize * model.contactCount(), 0.0);
  for (std::size_t e : system.countedElements())
    if (model.isContact(e)) {
      const core::CslState& c = model.committed(e);
      const Eigen::Vector3d& strain = model.committedStrain(e);
      double* x = v.data() + kContactStateSize * e;
      x[0] = c.damage;
      x[1] = c.maxNormal;
      x[2] = c.maxShear;
      x[3] = c.dissipated;
      x[4] = strain[0];
      x[5] = strain[1];
      x[6] = strain[2];
    }
  MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, mpi.comm);
  return v;
}

// An elastic interface contact that the CSL law would have damaged this far is cracked, held by it.
constexpr double kHeldDamage = 0.9;

// Elastic interface contacts hold a crack: one of them at least is cracked under its law, and they
// would have dissipated more than the warning share of the energy (either alone is common before
// the peak: the first damage, or one overstrained contact next to a crack at mid-span).
bool holdsCrack(const SavedState& s) {
  return s.heldInterfaceContacts > 0 && s.heldInterfaceShare > BandEdgeCheck::kWarningShare;
}

// The saved state (damage and dissipated energy per contact) from the gathered contact states.
SavedState gatherState(const coupling::FractureModel& model, const coupling::LinearSystem& system,
                       const Eigen::VectorXd& q, std::size_t particles, const MpiContext& mpi) {
  const std::vector<double> states = gatherContactStates(model, system, mpi);
  SavedState s;
  double heldEnergy = 0;  // what the elastic interface contacts would have dissipated under their law
  for (std::size_t k = 0; k < model.contactCount(); ++k) {
    s.damage.push_back(states[kContactStateSize * k]);
    s.dissipated.push_back(states[kContactStateSize * k + 3] * model.elastic().discrete().contacts()[k].kinematics.area());
    if (!model.staysElastic(k)) continue;
    const double* strain = states.data() + kContactStateSize * k + 4;
    const core::CslState law = model.stateUnderLaw(k, Eigen::Vector3d(strain[0], strain[1], strain[2]));
    heldEnergy += law.dissipated * model.elastic().discrete().contacts()[k].kinematics.area();
    if (law.damage >= kHeldDamage) ++s.heldInterfaceContacts;
  }
  double dissipated = heldEnergy;
  for (double e : s.dissipated) dissipated += e;
  s.heldInterfaceShare = dissipated > 0 ? heldEnergy / dissipated : 0;
  const Eigen::VectorXd withRotations = model.elastic().withInterfaceKinematics(q);
  s.displacements.assign(withRotations.data(), withRotations.data() + 6 * particles);
  return s;
}

std::string duration(double seconds) {
  char b[32];
  if (seconds < 120) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(b, sizeof b, "%.1f min", seconds / 60);
  else std::snprintf(b, sizeof b, "%.1f h", seconds / 3600);
  return b;
}

// How the step's tangent attempt ended, for the progress line ("" when it simply converged).
std::string stallNote(const coupling::StepOutcome& o) {
  if (o.secantFallback) return ", secant fallback";
  if (o.unloadingChecked) return ", stall rescue with unloading checks";
  if (o.stallRescued) return ", stall rescue";
  if (!o.stallAccepted) return "";
  char b[64];
  std::snprintf(b, sizeof b, ", stalled: accepted at %.3g", o.residual);
  return b;
}

// A run killed while writing leaves its temporary files (NAME.partial.PID): removes those of this
// result, its checkpoint and its XDMF file (the complete files are never touched).
void removeLeftoverPartialFiles(const std::string& resultFile, const MpiContext& mpi) {
  if (!mpi.root()) return;
  namespace fs = std::filesystem;
  const fs::path result(resultFile);
  const fs::path directory = result.has_parent_path() ? result.parent_path() : fs::path(".");
  const std::string prefixes[] = {result.filename().string() + ".partial.",
                                  fs::path(checkpointFileName(resultFile)).filename().string() + ".partial.",
                                  fs::path(fileStem(resultFile) + ".xdmf").filename().string() + ".partial."};
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(directory, ec))
    for (const auto& prefix : prefixes)
      if (entry.path().filename().string().rfind(prefix, 0) == 0) fs::remove(entry.path(), ec);
}

// The measuring and loading pieces of the beam, each input error named by its key.
struct BeamInstruments {
  coupling::RigidMaster plate;
  // The crack-mouth gauge; on an unnotched beam the same finite-base gauge across mid-span (the
  // elongation of the bottom face over CMOD Gauge Length), as the experiment's gauge.
  coupling::LinearFunctional cmod;
  std::vector<coupling::LinearFunctional> gauges;  // Gauge control: adjacent gauges centred at mid-span
};

BeamInstruments beamInstruments(const RunJob& job, const core::MesoStructure& band, const std::string& root) {
  BeamInstruments b;
  try {
    b.plate = coupling::loadingPlate(band, 0.5 * job.plateWidth);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(root + "/Loading/Plate Width", std::to_string(job.plateWidth), e.what());
  }
  try {
    b.cmod = coupling::bottomOpeningGauge(band, 0.0, 0.5 * job.cmodGaugeLength);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(root + "/Loading/CMOD Gauge Length", std::to_string(job.cmodGaugeLength), e.what());
  }
  if (job.control != RunControl::Gauge) return b;
  for (int g = 0; g < job.gaugeCount; ++g) {
    const double centre = (g - 0.5 * (job.gaugeCount - 1)) * job.gaugeLength;
    try {
      b.gauges.push_back(coupling::bottomOpeningGauge(band, centre, 0.5 * job.gaugeLength));
    } catch (const std::invalid_argument& e) {
      throw input::InputError(root + "/Loading/Gauge Length", std::to_string(job.gaugeLength), e.what());
    }
  }
  return b;
}

}  // namespace

int runRunJob(const RunJob& job, const Teuchos::ParameterList& effective, const MpiContext& mpi, std::ostream& log,
              const std::string& restartFrom) {
  const auto start = Clock::now();
  const std::string root = effective.name();
  requireWritableDirectory(job.meso.output.file, root + "/Output/File", mpi);
  removeLeftoverPartialFiles(job.meso.output.file, mpi);
  // Every rank builds the same geometry and model from the seed; the system is partitioned.
  const core::MesoStructure band = core::buildMesoStructure(job.meso.specimen, job.meso.placement);
  const core::BeamHexMesh mesh = core::buildBeamHexMesh(job.meso.specimen, band.placement, job.elementSize);
  const coupling::CoupledBeamModel elastic(band, mesh, job.discrete, job.feYoungModulus, job.fePoissonRatio, job.interfaceRotations);
  const std::vector<double> multipliers = facetMultipliers(job.field, band, root + "/Random Field");
  std::unique_ptr<coupling::FractureModel> model;
  try {
    model = std::make_unique<coupling::FractureModel>(elastic, job.csl, multipliers, job.interfaceContacts);
  } catch (const std::invalid_argument& e) {
    throw input::InputError(root + "/Material/Tensile Fracture Energy", std::to_string(job.csl.gt),
                            std::string("too small for the contacts: ") + e.what());
  }
  const BeamInstruments instruments = beamInstruments(job, band, root);
  const coupling::LinearFunctional& cmod = instruments.cmod;
  const std::vector<coupling::LinearFunctional>& gauges = instruments.gauges;
  const coupling::DofLayout layout(*model, coupling::threePointBendSupports(elastic, mesh), {instruments.plate}, mpi.size);
  coupling::LinearSystem system(*model, layout, job.linear, mpi.comm);
  const Eigen::Index plateDof = 6 * static_cast<Eigen::Index>(layout.masterNode(0)) + 1;
  Eigen::VectorXd fRef = Eigen::VectorXd::Zero(layout.equationCount());
  fRef[plateDof] = -1;  // a unit load downwards on the plate: lambda is the load P in N
  const coupling::LinearFunctional deflection{{{plateDof, -1.0}}};
  const Eigen::VectorXd gravity = layout.pad(coupling::selfWeight(*model, job.density));
  const coupling::ControlKind kind = job.control == RunControl::Load ? coupling::ControlKind::Load : coupling::ControlKind::Functional;
  const coupling::LinearFunctional& initialControl =
      job.control == RunControl::Cmod ? cmod : job.control == RunControl::Gauge ? gauges[gauges.size() / 2] : deflection;
  coupling::PathFollowing path(*model, system, fRef, gravity, kind, initialControl, job.path, mpi.comm);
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

  RunResult result;
  result.dofs = layout.equationCount();
  result.multipliers = multipliers;
  result.inputText = job.inputText;
  result.feNodes = mesh.nodes.size() - mesh.interfaceNodes[0].size() - mesh.interfaceNodes[1].size();
  result.feElements = mesh.elements.size();
  result.setupSeconds = secondsSince(start);
  const char* controlName = job.control == RunControl::Cmod    ? "CMOD"
                            : job.control == RunControl::Gauge ? "gauge"
                            : job.control == RunControl::Load  ? "load"
                                                               : "displacement";
  if (mpi.root())
    log << "mesofrac run: " << band.generators.size() << " particles, " << band.facets.size() << " contacts, " << result.feNodes
        << " FE nodes, " << result.feElements << " hex8, " << result.dofs << " DOFs on " << mpi.size << " rank(s); " << controlName
        << " control; NOX Newton, " << (job.path.stiffness == coupling::StiffnessKind::Tangent ? "tangent" : "secant")
        << (job.path.lineSearch == coupling::LineSearchKind::Backtrack ? ", backtracking line search" : ", full steps")
        << "; set-up " << duration(result.setupSeconds) << "\n" << std::flush;
  if (mpi.root() && !multipliers.empty()) {
    double mean = 0, low = multipliers.front(), high = low;
    for (double h : multipliers) {
      mean += h / static_cast<double>(multipliers.size());
      low = std::min(low, h);
      high = std::max(high, h);
    }
    log << "mesofrac run: random field " << job.field.libraryFile << " realization " << job.field.realization << ": H mean " << mean
        << ", range [" << low << ", " << high << "]\n";
  }

  const auto runStart = Clock::now();
  double secondsOffset = 0;  // a resumed run continues the clock of the checkpoint
  StepSizeRule stepSize(job.initialIncrement, job.minimumIncrement, job.maximumIncrement, job.fastIterations,
                        job.dissipationAfterPeak, job.damageIncrementTarget);
  const auto damageRatio = [&](const coupling::StepOutcome& o) { return o.maxDamageIncrement / job.path.maxDamageIncrement; };
  long long factorizationsRecorded = 0;
  auto record = [&](int step, const coupling::StepOutcome& o, int cutbacks) {
    const auto& st = path.state();
    HistoryRow h;
    h.step = step;
    h.control = st.control;
    h.load = st.lambda;
    h.cmod = cmod(path.displacements());
    for (const auto& g : gauges) h.gauges.push_back(g(path.displacements()));
    if (!gauges.empty()) h.activeGauge = step == 0 ? -1 : static_cast<int>(activeGauge);
    h.deflection = deflection(path.displacements());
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
    h.seconds = secondsOffset + secondsSince(start);
    result.history.push_back(h);
  };
  const BandEdgeCheck edgeCheck(band, 0.5 * job.meso.placement.dMax);
  auto saveState = [&]() {
    SavedState s = gatherState(*model, system, path.displacements(), band.generators.size(), mpi);
    s.bandEdgeShare = edgeCheck.edgeShare(s.dissipated);
    s.step = result.history.back().step;
    s.load = result.history.back().load;
    s.cmod = result.history.back().cmod;
    if (result.states.empty() || result.states.back().step != s.step) result.states.push_back(std::move(s));
  };

  int edgeWarningStep = -1;  // the saved state past the peak where the band-edge share first exceeded the warning level
  int heldWarningStep = -1;  // the saved state where elastic interface contacts first held a crack
  std::string stopped;  // why the run could not go on
  std::string completed;
  double peak = 0;
  double peakSeconds = 0;
  int firstStep = 1;
  if (!restartFrom.empty()) {
    const Checkpoint c = readCheckpoint(restartFrom, result);
    if (c.contactStates.size() != kContactStateSize * model->contactCount() || c.displacements.size() != layout.equationCount())
      throw input::InputError("the checkpoint '" + restartFrom + "' does not match the model of its input: it holds " +
                              std::to_string(c.contactStates.size() / kContactStateSize) + " contacts and " +
                              std::to_string(c.displacements.size()) + " equations, the model built now " +
                              std::to_string(model->contactCount()) + " and " + std::to_string(layout.equationCount()) +
                              " (a model default changed since it was written, e.g. Meso-Structure/Interface "
                              "Subdivision, automatic since 2026-12-17: resume it with the mesofrac that wrote it)");
    std::size_t damagedElastic = 0;
    for (std::size_t k = 0; k < model->contactCount(); ++k)
      if (model->staysElastic(k) && c.contactStates[kContactStateSize * k] > 0) ++damagedElastic;
    if (damagedElastic > 0)
      throw input::InputError(root + "/Finite Elements/Interface Contacts", "'Elastic'",
                              "the checkpoint '" + restartFrom + "' has damage on " + std::to_string(damagedElastic) +
                                  " interface contacts, which its input keeps elastic: it was not written with this input "
                                  "(its interface contacts could damage, 'Damaging')");
    for (std::size_t k = 0; k < model->contactCount(); ++k) {
      const double* x = c.contactStates.data() + kContactStateSize * k;
      core::CslState st;
      st.damage = x[0];
      st.maxNormal = x[1];
      st.maxShear = x[2];
      st.dissipated = x[3];
      model->setCommitted(k, st, Eigen::Vector3d(x[4], x[5], x[6]));
    }
    for (SavedState& s : result.states) s.bandEdgeShare = edgeCheck.edgeShare(s.dissipated);
    path.restore(c.displacements, c.state, c.lastSolutions, c.lastIncrement);
    stepSize.restore(c.stepSize);
    peak = c.peak;
    peakSeconds = c.peakSeconds;
    secondsOffset = result.history.empty() ? 0.0 : result.history.back().seconds;
    firstStep = c.step + 1;
    if (mpi.root()) log << "mesofrac run: resumed from " << restartFrom << " after step " << c.step << "\n";
    const ParameterChanges changes = parameterChanges(c.parameters, input::toYaml(effective));
    if (mpi.root() && !changes.empty()) {
      const auto join = [](const std::vector<std::string>& lines) {
        std::string out;
        for (const auto& l : lines) out += (out.empty() ? "'" : ", '") + l + "'";
        return out.empty() ? std::string("nothing") : out;
      };
      log << "mesofrac run: warning: the effective parameters are not those the checkpoint was written with (a default "
          << "changed since, or its stored input was edited): it had " << join(changes.was) << "; now " << join(changes.now) << "\n";
    }
  } else if (job.selfWeight) {
    const coupling::StepOutcome o = path.applySelfWeight();
    if (!o.converged) stopped = "the self-weight step failed: " + o.failure;
    else record(0, o, 0);
    if (mpi.root() && system.heldMechanisms() > 0)
      log << "mesofrac run: " << system.heldMechanisms()
          << " node(s) with a local mechanism (a singular 6x6 block: too few or aligned contacts) held along it\n";
  } else {
    coupling::StepOutcome none;
    none.converged = true;
    record(0, none, 0);
  }
  if (stopped.empty() && restartFrom.empty()) saveState();
  double previousControl = path.state().control;
  auto switchToEnergyRelease = [&](int step, const char* why) {
    if (!stepSize.switchToEnergyRelease(path.lastIncrement().dissipation)) return false;
    if (mpi.root()) {
      char b[160];
      std::snprintf(b, sizeof b, "mesofrac run: step %d on under energy release control (%s), first increment %.4g mJ\n", step, why,
                    1e3 * stepSize.increment());
      log << b << std::flush;
    }
    return true;
  };
  const bool traceCutBacks = std::getenv("MESOFRAC_TRACE_CUTBACKS") != nullptr;  // why each attempt failed
  for (int step = firstStep; stopped.empty() && completed.empty(); ++step) {
    int cutbacks = 0;
    coupling::StepOutcome o;
    chooseGauge();
    if (job.balanceAgainstLargestLoad) path.setReferenceLoad(peak);
    while (true) {
      o = stepSize.energyRelease() ? path.advanceDissipation(stepSize.increment())
                                   : path.advance(path.state().control + stepSize.increment());
      if (o.converged) break;
      ++cutbacks;
      if (traceCutBacks && mpi.root()) log << "mesofrac run: step " << step << " cut back: " << o.failure << "\n" << std::flush;  // seen at once, not at the step's end
      if (cutbacks == 3 && switchToEnergyRelease(step, "the step under control failed 3 times")) continue;
      if (!stepSize.cutBack(o.damageRefused ? damageRatio(o) : 0.0)) {
        stopped = "step " + std::to_string(step) + " did not converge with " + stepSize.minimumText() + ": " + o.failure;
        break;
      }
    }
    if (!stopped.empty()) break;
    record(step, o, cutbacks);
    const HistoryRow& h = result.history.back();
    if (h.load > peak) {
      peak = h.load;
      peakSeconds = h.seconds;
    }
    const bool postPeak = h.load < peak;
    const double controlChange = h.control - previousControl;
    previousControl = h.control;
    if (postPeak && h.load < job.stopFraction * peak) {
      char b[96];
      std::snprintf(b, sizeof b, "the load fell below %g %% of its maximum", 100 * job.stopFraction);
      completed = b;
    }
    else if (h.control >= job.maximumControl) completed = "the control variable reached Loading/Maximum Control";
    else if (step >= job.maximumSteps) completed = "Loading/Maximum Steps reached";
    if (step % job.stateInterval == 0 || !completed.empty()) {
      saveState();
      const SavedState& saved = result.states.back();
      if (holdsCrack(saved) && heldWarningStep < 0) {
        heldWarningStep = step;
        if (mpi.root()) log << "mesofrac run: warning: at step " << step << " the interface contacts, kept elastic (Finite "
                            << "Elements/Interface Contacts: Elastic), would have dissipated " << std::lround(100 * saved.heldInterfaceShare)
                            << " % of the energy under their law (" << saved.heldInterfaceContacts << " of them past a damage of "
                            << kHeldDamage << "): a crack reached the band edge and is held there, and from here on the results "
                            << "are not those of the beam (widen Specimen/Band Width)\n";
      }
      if (postPeak && saved.bandEdgeShare > BandEdgeCheck::kWarningShare && edgeWarningStep < 0) {
        edgeWarningStep = step;
        if (mpi.root()) log << "mesofrac run: warning: at step " << step << " " << std::lround(100 * saved.bandEdgeShare) << " % of the dissipated energy lies within "
                            << "d_max/2 of the band's edges: the fracture reached the FE interface, and from here on the results are not "
                            << "those of the beam (widen Specimen/Band Width)\n";
      }
    }
    if (mpi.root()) {
      std::string left = "left: ? (before the peak)";
      if (postPeak) {
        std::vector<LoadTime> loadTimes;
        loadTimes.reserve(result.history.size());
        for (const HistoryRow& r : result.history) loadTimes.push_back({r.seconds, r.load});
        const std::optional<double> seconds = remainingSeconds(loadTimes, peak, peakSeconds, job.stopFraction);
        left = seconds ? "left: ~" + duration(*seconds) : std::string("left: ? (just past the peak)");
      }
      char line[256];
      std::snprintf(line, sizeof line, "step %5d  %s %.5g mm  P %.5g N  its %d (lin %d%s%s%s)  %s  %s\n", step,
                    job.control == RunControl::Load ? "CMOD" : controlName,
                    (job.control == RunControl::Load ? h.cmod : h.control) * 1e3, h.load, h.iterations, h.linearIterations,
                    cutbacks ? (", " + std::to_string(cutbacks) + " cut-backs").c_str() : "", stallNote(o).c_str(),
                    stepSize.energyRelease() ? ", energy release" : "", duration(h.seconds).c_str(), left.c_str());
      log << line << std::flush;
    }
    stepSize.grow(o.iterations, controlChange, damageRatio(o));
    if (postPeak) switchToEnergyRelease(step + 1, "past the peak");
    if (job.checkpointInterval > 0 && step % job.checkpointInterval == 0 && completed.empty()) {
      Checkpoint c;
      c.step = step;
      c.stepSize = stepSize.state();
      c.peak = peak;
      c.peakSeconds = peakSeconds;
      c.state = path.state();
      c.displacements = path.displacements();
      c.lastSolutions = path.lastSolutions();
      c.lastIncrement = path.lastIncrement();
      c.contactStates = gatherContactStates(*model, system, mpi);
      system.renewFactors();  // a run resumed here starts without factors
      if (mpi.root()) {
        result.status = "running: checkpoint after step " + std::to_string(step);
        writeCheckpoint(job.meso.output.file, effective, band, result, c);
      }
    }
  }
  if (!result.history.empty()) saveState();
  result.runSeconds = secondsSince(runStart);
  result.status = stopped.empty() ? "completed: " + completed : "stopped: " + stopped;
  if (mpi.root()) {
    writeRunResult(job.meso.output.file, effective, band, result);
    log << "mesofrac run: " << result.status << "; peak load " << peak << " N; " << (result.history.empty() ? 0 : result.history.size() - 1) << " steps in "
        << duration(result.runSeconds) << "\n"
        << "mesofrac run: linear solver: " << system.factorizations() << " factorizations in " << duration(system.factorizationSeconds())
        << ", " << system.krylovIterations() << " Krylov iterations in " << duration(system.krylovSeconds());
    if (system.factorizationCost() > 0) log << "; a factorization weighed as " << std::lround(system.factorizationCost()) << " iterations";
    if (path.unloadingResolves() > 0) log << "; " << path.unloadingResolves() << " directions solved again for the contacts they unload";
    log << "\n";
    if (!result.states.empty() && result.states.back().bandEdgeShare > BandEdgeCheck::kWarningShare)
      log << "mesofrac run: warning: " << std::lround(100 * result.states.back().bandEdgeShare)
          << " % of the dissipated energy lies within d_max/2 of the band's edges (the FE interface)"
          << (edgeWarningStep >= 0 ? ", past the peak from step " + std::to_string(edgeWarningStep) + " on" : std::string())
          << ": not the fracture of the beam; widen Specimen/Band Width\n";
    if (!result.states.empty() && holdsCrack(result.states.back()))
      log << "mesofrac run: warning: the elastic interface contacts would have dissipated "
          << std::lround(100 * result.states.back().heldInterfaceShare) << " % of the energy at the end under their law ("
          << result.states.back().heldInterfaceContacts << " of them past a damage of " << kHeldDamage
          << "): they hold a crack; not the fracture of the beam; widen Specimen/Band Width\n";
    log << "mesofrac run: wrote " << job.meso.output.file << " and " << fileStem(job.meso.output.file) << ".xdmf\n";
    if (job.meso.output.plot) deferPlot(job.meso.output.file, fileStem(job.meso.output.file) + "_load.png", job.meso.output.plotSliceZ, log);
  }
  if (!stopped.empty()) {
    if (mpi.root()) log << "mesofrac: the run stopped early: " << stopped << "\n";
    return 1;
  }
  return 0;
}

}  // namespace mesofrac::app
