#include "mesofrac/run/checkpoint_file.hpp"

#include <algorithm>
#include <cstdio>
#include <iterator>
#include <set>
#include <sstream>

#include "mesofrac/coupling/fracture_model.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/io/regular_file.hpp"
#include "mesofrac/run/output_spec.hpp"

namespace mesofrac::run {

namespace {

constexpr int kStateSize = coupling::FractureModel::kPackedStateSize;

std::vector<double> toStd(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }
Eigen::VectorXd toEigen(const std::vector<double>& v) { return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())); }

}  // namespace

CheckpointError::CheckpointError(const std::string& file, const std::string& why)
    : input::InputError("the checkpoint '" + file + "' cannot be used: " + why) {}

namespace {

// Opens a checkpoint and checks what it declares to be.
io::Hdf5File openCheckpoint(const std::string& checkpointFile) {
  const std::string problem = io::regularFileProblem(checkpointFile);
  if (!problem.empty()) throw CheckpointError(checkpointFile, problem);
  try {
    io::Hdf5File file(checkpointFile, io::Hdf5File::Mode::ReadOnly);
    if (!file.exists("/checkpoint/scalars"))
      throw CheckpointError(checkpointFile, "it is not a mesofrac run checkpoint (it holds no /checkpoint)");
    if (file.hasAttribute("/checkpoint", "format")) {  // (checkpoints before the format attribute have none)
      const std::string format = file.readStringAttribute("/checkpoint", "format");
      if (format != kCheckpointFormat)
        throw CheckpointError(checkpointFile, "its format is '" + format + "', this mesofrac reads '" + kCheckpointFormat +
                                                  "' (written by another version: resume it with that one)");
    }
    return file;
  } catch (const CheckpointError&) {
    throw;
  } catch (const std::exception& e) {
    throw CheckpointError(checkpointFile, std::string("it cannot be read as HDF5 (") + e.what() + "): truncated or damaged");
  }
}

}  // namespace

std::string checkpointFileName(const std::string& resultFile) { return fileStem(resultFile) + ".checkpoint.h5"; }

void writeCheckpoint(const std::string& resultFile, const Teuchos::ParameterList& effective, const core::MesoStructure& band,
                     const FractureRunResult& result, const std::string& inputText, const coupling::FractureCheckpoint& c) {
  io::AtomicOutput output({checkpointFileName(resultFile)});
  {
    io::Hdf5File file(output.temporaryName(0), io::Hdf5File::Mode::Create);
    writeRunContent(file, effective, band, result, inputText);
    file.writeDoubles("/checkpoint/scalars",
                      std::vector<double>{static_cast<double>(c.step), c.stepSize.increment, c.peak, c.peakSeconds, c.state.lambda,
                                          c.state.gravity, c.state.control, c.state.externalWork, c.state.energy.elastic,
                                          c.state.energy.dissipated, c.stepSize.energyRelease ? 1.0 : 0.0, c.stepSize.dissipationIncrement,
                                          c.stepSize.minimumDissipation, c.lastIncrement.dLambda, c.lastIncrement.dissipation});
    file.writeAttribute("/checkpoint/scalars", "entries",
                        std::string("step, increment, peak load, seconds at the peak, lambda, gravity factor, control, "
                                    "external work, elastic energy, dissipated energy, energy release control (0/1), its "
                                    "increment, its minimum, the last step's load and dissipation increments"));
    if (c.lastIncrement.dq.size() > 0) file.writeDoubles("/checkpoint/last_increment", toStd(c.lastIncrement.dq));
    file.writeDoubles("/checkpoint/displacements", toStd(c.displacements));
    for (std::size_t k = 0; k < c.lastSolutions.size(); ++k)
      file.writeDoubles("/checkpoint/last_solution_" + std::to_string(k), toStd(c.lastSolutions[k]));
    file.writeAttribute("/checkpoint/scalars", "last solutions", static_cast<std::int64_t>(c.lastSolutions.size()));
    file.writeDoubles("/checkpoint/contact_states", c.contactStates.data(),
                      {c.contactStates.size() / kStateSize, static_cast<std::size_t>(kStateSize)});
    if (c.factors.present) {  // the reused Cholesky factors: the values they factorize, the renewal rule's state
      file.writeDoubles("/checkpoint/factors/values", c.factors.values);
      file.writeAttribute("/checkpoint/factors/values", "refactor next", static_cast<std::int64_t>(c.factors.refactorNext));
      file.writeAttribute("/checkpoint/factors/values", "cycle iterations", c.factors.cycleIterations);
      file.writeAttribute("/checkpoint/factors/values", "cycle columns", static_cast<std::int64_t>(c.factors.cycleColumns));
    }
    file.writeAttribute("/checkpoint", "format", std::string(kCheckpointFormat));
    file.close();
  }
  output.commit();
}

std::string checkpointInput(const std::string& checkpointFile) {
  const io::Hdf5File file = openCheckpoint(checkpointFile);
  try {
    return file.readString("/input/source");
  } catch (const std::exception& e) {
    throw CheckpointError(checkpointFile, std::string("its input cannot be read (") + e.what() + ")");
  }
}

int checkpointStep(const std::string& checkpointFile) {
  const io::Hdf5File file = openCheckpoint(checkpointFile);
  std::vector<double> scalars;
  try {
    scalars = file.readDoubles("/checkpoint/scalars");
  } catch (const std::exception& e) {
    throw CheckpointError(checkpointFile, std::string("its scalars cannot be read (") + e.what() + ")");
  }
  if (scalars.empty() || !(scalars[0] >= 0)) throw CheckpointError(checkpointFile, "its step is missing or negative");
  return static_cast<int>(scalars[0]);
}

ParameterChanges parameterChanges(const std::string& before, const std::string& now) {
  const auto lines = [](const std::string& text) {
    std::multiset<std::string> out;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.insert(line);
    return out;
  };
  const std::multiset<std::string> a = lines(before), b = lines(now);
  const auto trimmed = [](const std::string& line) { return line.substr(std::min(line.find_first_not_of(' '), line.size())); };
  ParameterChanges changes;
  std::vector<std::string> onlyA, onlyB;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(onlyA));
  std::set_difference(b.begin(), b.end(), a.begin(), a.end(), std::back_inserter(onlyB));
  for (const auto& l : onlyA) changes.was.push_back(trimmed(l));
  for (const auto& l : onlyB) changes.now.push_back(trimmed(l));
  return changes;
}

namespace {

Checkpoint readCheckpointContent(const io::Hdf5File& file, FractureRunResult& result) {
  Checkpoint read;
  coupling::FractureCheckpoint& c = read.state;
  const std::vector<double> s = file.readDoubles("/checkpoint/scalars");
  if (s.size() < 10) throw std::runtime_error("/checkpoint/scalars holds " + std::to_string(s.size()) + " values, not 10 or more");
  c.step = static_cast<int>(s[0]);
  c.stepSize.increment = s[1];
  c.peak = s[2];
  c.peakSeconds = s[3];
  c.state.lambda = s[4];
  c.state.gravity = s[5];
  c.state.control = s[6];
  c.state.externalWork = s[7];
  c.state.energy.elastic = s[8];
  c.state.energy.dissipated = s[9];
  c.displacements = toEigen(file.readDoubles("/checkpoint/displacements"));
  if (s.size() >= 15) {  // (older checkpoints have neither these nor the last increment)
    c.stepSize.energyRelease = s[10] != 0.0;
    c.stepSize.dissipationIncrement = s[11];
    c.stepSize.minimumDissipation = s[12];
    c.lastIncrement.dLambda = s[13];
    c.lastIncrement.dissipation = s[14];
  }
  if (file.exists("/checkpoint/last_increment")) c.lastIncrement.dq = toEigen(file.readDoubles("/checkpoint/last_increment"));
  const auto solutions = file.readInt64Attribute("/checkpoint/scalars", "last solutions");
  for (std::int64_t k = 0; k < solutions; ++k)
    c.lastSolutions.push_back(toEigen(file.readDoubles("/checkpoint/last_solution_" + std::to_string(k))));
  c.contactStates = file.readDoubles("/checkpoint/contact_states");
  if (file.exists("/checkpoint/factors/values")) {  // (older checkpoints: none, the resumed run factorizes anew)
    const std::string v = "/checkpoint/factors/values";
    c.factors.present = true;
    c.factors.values = file.readDoubles(v);
    c.factors.refactorNext = file.readInt64Attribute(v, "refactor next") != 0;
    c.factors.cycleIterations = file.readDoubleAttribute(v, "cycle iterations");
    c.factors.cycleColumns = file.readInt64Attribute(v, "cycle columns");
  }
  read.parameters = file.readString("/input/parameters");

  // The history and states so far.
  auto col = [&](const char* name) { return file.readDoubles(std::string("/history/") + name); };
  const auto step = col("step"), control = col("control"), load = col("load"), cmod = col("cmod"), deflection = col("deflection"),
             iterations = col("iterations"), linear = col("linear_iterations"), cutbacks = col("cutbacks"), residual = col("residual"),
             work = col("external_work"), elastic = col("elastic_energy"), dissipated = col("dissipated_energy"), seconds = col("seconds");
  // Checkpoints before factorization counts were recorded: none known.
  const std::vector<double> factorizations =
      file.exists("/history/factorizations") ? col("factorizations") : std::vector<double>(step.size(), 0.0);
  const std::vector<double> dissipationControl =
      file.exists("/history/dissipation_control") ? col("dissipation_control") : std::vector<double>(step.size(), 0.0);
  std::vector<std::size_t> gaugeDims;
  const bool hasGauges = file.exists("/history/gauges");
  const std::vector<double> gauges = hasGauges ? file.readDoubles("/history/gauges", &gaugeDims) : std::vector<double>();
  const std::vector<double> active = hasGauges ? col("active_gauge") : std::vector<double>();
  // Every column has a row per step (a file of another kind or a damaged one may not).
  for (const std::vector<double>* column : {&control, &load, &cmod, &deflection, &iterations, &linear, &cutbacks, &residual, &work,
                                            &elastic, &dissipated, &seconds, &factorizations, &dissipationControl})
    if (column->size() != step.size()) throw std::runtime_error("the history's columns have different lengths");
  if (hasGauges && (gaugeDims.size() != 2 || gaugeDims[0] != step.size() || active.size() != step.size()))
    throw std::runtime_error("the gauge history does not have a row per step");
  result.history.clear();
  for (std::size_t i = 0; i < step.size(); ++i) {
    HistoryRow h;
    h.step = static_cast<int>(step[i]);
    h.control = control[i];
    h.load = load[i];
    h.cmod = cmod[i];
    h.deflection = deflection[i];
    h.iterations = static_cast<int>(iterations[i]);
    h.linearIterations = static_cast<int>(linear[i]);
    h.cutbacks = static_cast<int>(cutbacks[i]);
    h.factorizations = static_cast<int>(factorizations[i]);
    h.dissipationControl = dissipationControl[i] != 0.0;
    h.residual = residual[i];
    h.externalWork = work[i];
    h.elasticEnergy = elastic[i];
    h.dissipatedEnergy = dissipated[i];
    h.seconds = seconds[i];
    if (hasGauges) {
      const std::size_t count = gaugeDims[1];
      h.gauges.assign(gauges.begin() + static_cast<std::ptrdiff_t>(i * count), gauges.begin() + static_cast<std::ptrdiff_t>((i + 1) * count));
      h.activeGauge = static_cast<int>(active[i]);
    }
    result.history.push_back(h);
  }
  result.states.clear();
  for (double stepValue : file.readDoubles("/states/steps")) {
    char name[32];
    std::snprintf(name, sizeof name, "/states/%06d", static_cast<int>(stepValue));
    const std::string g = name;
    SavedState st;
    st.step = static_cast<int>(stepValue);
    st.load = file.readDoubleAttribute(g, "load");
    st.cmod = file.readDoubleAttribute(g, "cmod");
    st.displacements = file.readDoubles(g + "/displacements");
    st.damage = file.readDoubles(g + "/damage");
    st.dissipated = file.readDoubles(g + "/dissipated_energy");
    // (The band-edge share is recomputed by the run; the held-contact figures need the strains of
    // that state: -1, not evaluated, in a checkpoint written before they were.)
    st.heldInterfaceContacts = file.hasAttribute(g, "held_interface_contacts") ? file.readInt64Attribute(g, "held_interface_contacts") : -1;
    st.heldInterfaceShare = file.hasAttribute(g, "held_interface_energy_share") ? file.readDoubleAttribute(g, "held_interface_energy_share") : -1;
    result.states.push_back(std::move(st));
  }
  return read;
}

}  // namespace

Checkpoint readCheckpoint(const std::string& checkpointFile, FractureRunResult& result) {
  const io::Hdf5File file = openCheckpoint(checkpointFile);
  try {
    return readCheckpointContent(file, result);
  } catch (const std::exception& e) {
    throw CheckpointError(checkpointFile, std::string("it is incomplete or damaged (") + e.what() + ")");
  }
}

}  // namespace mesofrac::run
