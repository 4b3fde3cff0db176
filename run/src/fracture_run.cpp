#include "mesofrac/run/fracture_run.hpp"

#include <unistd.h>

#include <filesystem>

#include "mesofrac/coupling/fracture_analysis.hpp"
#include "mesofrac/coupling/setting_error.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/run/checkpoint_file.hpp"
#include "mesofrac/run/root_write.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/run/result_file.hpp"
#include "mesofrac/run/run_parameters.hpp"

namespace mesofrac::run {

namespace {

bool isRoot(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank == 0;
}

// Throws input::InputError at `keyPath` on every rank when the directory of `file` is not writable.
void requireWritableDirectory(const std::string& file, const std::string& keyPath, MPI_Comm comm) {
  const auto slash = file.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : file.substr(0, slash + (slash == 0));
  int writable = isRoot(comm) ? (::access(dir.c_str(), W_OK) == 0) : 0;
  MPI_Bcast(&writable, 1, MPI_INT, 0, comm);
  if (!writable) throw input::InputError(keyPath, "'" + file + "'", "the directory '" + dir + "' does not exist or is not writable");
}

// A run killed while writing leaves its temporary files (NAME.partial.PID): removes those of this
// result, its checkpoint and its XDMF file (the complete files are never touched).
void removeLeftoverPartialFiles(const std::string& resultFile, MPI_Comm comm) {
  if (!isRoot(comm)) return;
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

// Writes the checkpoints when they are due and the result file at the end (rank 0; a failure
// reaches every rank).
class ResultFileWriter : public coupling::FractureObserver {
 public:
  ResultFileWriter(const Teuchos::ParameterList& effective, const coupling::FractureAnalysis& analysis, std::string file,
                   std::string inputText, MPI_Comm comm)
      : effective_(effective), analysis_(analysis), file_(std::move(file)), inputText_(std::move(inputText)), comm_(comm) {}

  void checkpointDue(const coupling::FractureRunResult& result, const coupling::FractureCheckpoint& checkpoint) override {
    writeOnRoot(comm_, [&] {
      try {
        writeCheckpoint(file_, effective_, analysis_.band(), result, inputText_, checkpoint);
      } catch (const io::OutputError& e) {
        throw io::OutputError(std::string(e.what()) + " (the run stops; its previous checkpoint, if any, is kept)", e.reports(),
                              e.everyRank());
      }
    });
  }
  void finished(const coupling::FractureRunResult& result) override {
    writeOnRoot(comm_, [&] {
      try {
        writeRunResult(file_, effective_, analysis_.band(), result, inputText_);
      } catch (const io::OutputError& e) {
        throw io::OutputError(std::string(e.what()) + " (no result file was replaced; the last checkpoint, if any, is kept)",
                              e.reports(), e.everyRank());
      }
    });
  }

 private:
  const Teuchos::ParameterList& effective_;
  const coupling::FractureAnalysis& analysis_;
  const std::string file_, inputText_;
  MPI_Comm comm_;
};

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "'" : ", '") + l + "'";
  return out.empty() ? std::string("nothing") : out;
}

}  // namespace

const input::Schema& runSchema() {
  static const input::Schema schema = [] {
    input::Schema s("mesofrac");
    input::Schema::declare(s.root(), "Job", std::string("run"), "what the file asks for: 'run' (a fracture test of a beam)",
                           input::oneOf({"run"}));
    declareMeshParameters(s);
    declareRunParameters(s);
    declareOutputParameters(s);
    return s;
  }();
  return schema;
}

Teuchos::ParameterList validateRunInput(const Teuchos::ParameterList& user) { return runSchema().validate(user); }

coupling::FractureRunResult runFracture(const Teuchos::ParameterList& effective, MPI_Comm comm, const RunOptions& options) {
  return runFracture(effective, runInputFromParameters(effective), comm, options);
}

coupling::FractureRunResult runFracture(const Teuchos::ParameterList& effective, const RunInput& in, MPI_Comm comm,
                                        const RunOptions& options) {
  const std::string root = effective.name();
  if (options.writeFiles) {
    requireWritableDirectory(in.output.file, root + "/Output/File", comm);
    removeLeftoverPartialFiles(in.output.file, comm);
  }
  coupling::FractureObserver none;
  coupling::FractureObserver& log = options.observer ? *options.observer : none;
  try {
    coupling::FractureAnalysis analysis(in.settings, comm);
    if (options.modelBuilt) options.modelBuilt(analysis);
    if (!options.restartFrom.empty()) {
      coupling::FractureRunResult soFar;
      const Checkpoint c = readCheckpoint(options.restartFrom, soFar);
      try {
        analysis.resume(c.state, std::move(soFar));
      } catch (const coupling::SettingError&) {
        throw;
      } catch (const std::invalid_argument& e) {
        throw input::InputError("the checkpoint '" + options.restartFrom + "' " + e.what());
      }
      log.message("resumed from " + options.restartFrom + " after step " + std::to_string(c.state.step));
      const ParameterChanges changes = parameterChanges(c.parameters, input::toYaml(effective));
      if (!changes.empty())
        log.message("warning: the effective parameters are not those the checkpoint was written with (a default changed "
                    "since, or its stored input was edited): it had " +
                    joined(changes.was) + "; now " + joined(changes.now));
    }
    const std::string inputText = options.inputText.empty() ? input::toYaml(effective) : options.inputText;
    ResultFileWriter files(effective, analysis, in.output.file, inputText, comm);
    std::vector<coupling::FractureObserver*> observers{&log};
    if (options.writeFiles) observers.push_back(&files);
    coupling::ObserverChain chain(observers);
    return analysis.run(&chain);
  } catch (const coupling::SettingError& e) {
    throw asInputError(e, root);
  }
}

}  // namespace mesofrac::run
