#include "mesofrac/study/study_runner.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "mesofrac/coupling/fracture_analysis.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/atomic_output.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mesofrac/run/checkpoint_file.hpp"
#include "mesofrac/run/field_library_file.hpp"
#include "mesofrac/run/fracture_run.hpp"
#include "mesofrac/run/output_spec.hpp"
#include "mesofrac/run/root_write.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "mesofrac/study/study_statistics.hpp"
#include "mesofrac/study/summary_file.hpp"
#include "group_error_agreement.hpp"
#include "shared_item_queue.hpp"

namespace mesofrac::study {

namespace {

namespace fs = std::filesystem;

int rankOf(MPI_Comm comm) {
  int r = 0;
  MPI_Comm_rank(comm, &r);
  return r;
}
int sizeOf(MPI_Comm comm) {
  int s = 1;
  MPI_Comm_size(comm, &s);
  return s;
}
bool rootSays(bool onRoot, MPI_Comm comm) {
  int v = onRoot ? 1 : 0;
  MPI_Bcast(&v, 1, MPI_INT, 0, comm);
  return v != 0;
}

std::string duration(double seconds) {
  char b[32];
  if (seconds < 120) std::snprintf(b, sizeof b, "%.0f s", seconds);
  else if (seconds < 7200) std::snprintf(b, sizeof b, "%.1f min", seconds / 60);
  else std::snprintf(b, sizeof b, "%.1f h", seconds / 3600);
  return b;
}

// The run's steps and messages in DIRECTORY/items/NAME.log (the group's first rank).
class ItemLog : public coupling::FractureObserver {
 public:
  ItemLog(const std::string& file, bool root) {
    if (root) out_.open(file, std::ios::app);
  }
  void started(const coupling::FractureRunResult& r) override {
    line("model: " + std::to_string(r.particles) + " particles, " + std::to_string(r.contacts) + " contacts, " +
         std::to_string(r.dofs) + " DOFs");
  }
  void stepAccepted(const coupling::FractureRunResult& r, const coupling::StepReport& s) override {
    const coupling::HistoryRow& h = r.history.back();
    char b[200];
    std::snprintf(b, sizeof b, "step %d  load %.6g N  cmod %.6g mm  its %d (lin %d, %d cut-backs%s)  %.1f s", h.step, h.load,
                  1e3 * h.cmod, h.iterations, h.linearIterations, s.cutbacks, s.energyRelease ? ", energy release" : "", h.seconds);
    line(b);
  }
  void message(const std::string& text) override { line(text); }
  void finished(const coupling::FractureRunResult& r) override { line(r.statusText()); }

 private:
  void line(const std::string& text) {
    if (out_.is_open()) out_ << text << std::endl;
  }
  std::ofstream out_;
};

void removeFile(const std::string& name) {
  std::error_code ec;
  fs::remove(name, ec);
}

// A test hook: MESOFRAC_TEST_ITEM_FAULT=NAME:RANK (RANK a rank of the group, or "all") makes item NAME
// throw on that rank before its run starts, as a fault of one process would (tests/study: "lone-fault").
void injectTestFault(const std::string& item, MPI_Comm comm) {
  const char* fault = std::getenv("MESOFRAC_TEST_ITEM_FAULT");
  if (!fault) return;
  const std::string spec(fault);
  const std::size_t colon = spec.rfind(':');
  if (colon == std::string::npos || spec.substr(0, colon) != item) return;
  const std::string rank = spec.substr(colon + 1);
  if (rank == "all" || rank == std::to_string(rankOf(comm)))
    throw std::runtime_error("a test fault (MESOFRAC_TEST_ITEM_FAULT) on rank " + std::to_string(rankOf(comm)));
}

// One item on `comm`: its summary (status "failed" when the run could not be done at all). `errorComm`
// (a duplicate of `comm`) is where the ranks that caught an error agree that it is the group's.
RunSummary runItem(const StudySpec& spec, const StudyItem& item, MPI_Comm comm, MPI_Comm errorComm) {
  const bool root = rankOf(comm) == 0;
  const std::string result = resultFileName(spec, item);
  const std::string checkpoint = run::checkpointFileName(result);
  const bool resume = rootSays(root && fs::exists(checkpoint), comm);
  ItemLog log(spec.directory + "/items/" + item.name + ".log", root);
  RunSummary summary;
  const auto attempt = [&](bool fromCheckpoint) {
    const run::RunInput input = run::runInputFromParameters(item.input);
    core::MesoStructure band;
    run::RunOptions options;
    options.writeFiles = true;  // the checkpoints a killed study continues from, and the result file
    options.restartFrom = fromCheckpoint ? checkpoint : std::string();
    options.observer = &log;
    options.modelBuilt = [&band](const coupling::FractureAnalysis& a) { band = a.band(); };
    if (fromCheckpoint) log.message("continuing from " + checkpoint);
    injectTestFault(item.name, comm);
    const coupling::FractureRunResult r = run::runFracture(item.input, input, comm, options);
    return summarize(r, band, input.settings, spec.summary);
  };
  try {
    try {
      summary = attempt(resume);
    } catch (const run::CheckpointError& e) {
      if (!resume) throw;
      // A damaged checkpoint (a disk fault, an edit) costs the steps it held, not the item.
      log.message(std::string(e.what()) + "; the item starts anew");
      if (root) removeFile(checkpoint);
      summary = attempt(false);
    }
  } catch (const io::OutputError& e) {
    // A fault of the disk, not of the item: recording the item as failed would skip it for good.
    throw io::OutputError("study item " + item.name + ": " + e.what() + "; the study stops (the items done are kept: free the space "
                          "and run the study again to continue)", e.reports(), e.everyRank());
  } catch (const std::exception& e) {
    agreeOnGroupError(errorComm, item.name, e.what());  // aborts the study if this rank failed alone
    summary = RunSummary{};
    summary.status = "failed";
    summary.reason = e.what();
    log.message("failed: " + summary.reason);
  }
  summary.item = item.name;
  summary.geometry = item.geometry;
  summary.seed = item.seed;
  summary.library = item.library;
  summary.realization = item.realization;
  run::writeOnRoot(comm, [&] {
    try {
      writeSummary(summaryFileName(spec, item), summary);
    } catch (const io::OutputError& e) {
      throw io::OutputError("study item " + item.name + ": " + e.what() + "; the study stops (the items done are kept: free the "
                            "space and run the study again to continue)", e.reports(), e.everyRank());
    }
    removeFile(checkpoint);  // the summary is what a resumed study looks for; the checkpoint is done with
    if (!spec.keepResultFiles) {
      removeFile(result);
      removeFile(run::fileStem(result) + ".xdmf");
    }
  });
  MPI_Barrier(comm);
  return summary;
}

std::string summaryLine(const RunSummary& s) {
  std::ostringstream o;
  o.precision(5);
  o << s.item << " " << s.status;
  if (s.status == "failed") {
    o << ": " << s.reason;
    return o.str();
  }
  o << ": P_max " << s.peakLoad << " N, sigma_N " << 1e-6 * s.nominalStrength << " MPa, " << s.steps << " steps, "
    << duration(s.seconds);
  if (s.status == "stopped") o << " (" << s.reason << ")";
  return o.str();
}

}  // namespace

void prepareStudyDirectory(const StudySpec& spec, MPI_Comm world) {
  std::string problem;
  if (rankOf(world) == 0) {
    std::error_code ec;
    fs::create_directories(spec.directory + "/items", ec);
    if (ec) problem = ec.message();
  }
  const bool failed = rootSays(!problem.empty(), world);
  if (failed)
    throw input::InputError("mesofrac/Study/Directory", "'" + spec.directory + "'",
                            "a directory this study can create and write" + (problem.empty() ? std::string() : " (" + problem + ")"));
}

void buildStudyFields(const StudyPlan& plan, MPI_Comm world, std::ostream& log) {
  std::string problem;
  if (rankOf(world) == 0) {
    for (const PlannedField& field : plan.fields) {
      if (fs::exists(field.file)) continue;
      try {
        fs::create_directories(fs::path(field.file).parent_path());
        const run::FieldJob job = run::fieldJobFromParameters(field.input);
        const run::BuiltFieldLibrary built = run::buildFieldLibrary(job);
        io::AtomicOutput out({field.file});
        {
          io::Hdf5File file(out.temporaryName(0), io::Hdf5File::Mode::Create);
          run::writeFieldLibrary(file, field.input, job, built);
          file.close();
        }
        out.commit();
        log << "study: built the field library " << field.file << " (" << built.library.decomposition().modeCount() << " modes, "
            << built.library.realizationCount() << " realizations) in " << duration(built.seconds) << "\n" << std::flush;
      } catch (const std::exception& e) {
        problem = "the field library " + field.file + " could not be built: " + e.what();
        break;
      }
    }
  }
  const bool failed = rootSays(!problem.empty(), world);
  if (failed) throw std::runtime_error(problem.empty() ? "a field library could not be built" : problem);
}

StudyRunReport runStudy(const StudySpec& spec, const StudyPlan& plan, MPI_Comm world, std::ostream& log,
                        const StudyRunOptions& options) {
  buildStudyFields(plan, world, log);
  const int worldSize = sizeOf(world);
  const int groups = options.onlyItem ? 1 : std::max(1, worldSize / spec.ranksPerRun);
  const int group = options.onlyItem ? 0 : std::min(rankOf(world) / spec.ranksPerRun, groups - 1);
  MPI_Comm comm;
  MPI_Comm_split(world, group, rankOf(world), &comm);
  MPI_Comm errorComm;
  MPI_Comm_dup(comm, &errorComm);
  const bool root = rankOf(comm) == 0, worldRoot = rankOf(world) == 0;

  // The items to run, largest first; world rank 0 looks for the summaries of those done before.
  const std::vector<std::size_t> candidates =
      options.onlyItem ? std::vector<std::size_t>{*options.onlyItem} : itemsByCost(plan);
  std::vector<char> done(candidates.size(), 0);
  if (worldRoot)
    for (std::size_t k = 0; k < candidates.size(); ++k) done[k] = fs::exists(summaryFileName(spec, plan.items[candidates[k]]));
  MPI_Bcast(done.data(), static_cast<int>(done.size()), MPI_CHAR, 0, world);
  std::vector<std::size_t> todo;
  StudyRunReport report;
  double costToRun = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (done[k]) {
      if (worldRoot) ++report.skipped;  // counted once in the sums below
    } else {
      todo.push_back(candidates[k]);
      costToRun += plan.items[candidates[k]].cost;
    }
  }
  if (worldRoot && report.skipped > 0)
    log << "study: " << report.skipped << " item(s) done before, " << todo.size() << " to run\n" << std::flush;

  SharedItemQueue queue(world, todo.size(), costToRun);
  for (std::size_t k = queue.take(comm); k < todo.size(); k = queue.take(comm)) {
    const StudyItem& item = plan.items[todo[k]];
    const RunSummary s = runItem(spec, item, comm, errorComm);
    ++report.ran;
    report.failed += s.status == "failed";
    report.stopped += s.status == "stopped";
    if (root) {
      const SharedItemQueue::Progress p = queue.finished(item.cost, s.seconds);
      std::ostringstream line;
      line << "study: [" << p.finished << "/" << todo.size() << (groups > 1 ? " by group " + std::to_string(group) : std::string()) << "] "
           << summaryLine(s);
      if (p.finished < todo.size()) line << "; left: ~" << duration(p.secondsLeft(groups));
      log << line.str() << "\n" << std::flush;
    }
  }
  MPI_Comm_free(&errorComm);
  MPI_Comm_free(&comm);
  MPI_Barrier(world);
  // Every rank returns the same counts.
  int counts[4] = {report.ran, report.skipped, report.failed, report.stopped}, sums[4] = {0, 0, 0, 0};
  int groupRoot = root ? 1 : 0;
  for (int& c : counts) c *= groupRoot;
  MPI_Allreduce(counts, sums, 4, MPI_INT, MPI_SUM, world);
  return {sums[0], sums[1], sums[2], sums[3]};
}

std::size_t aggregateStudy(const StudySpec& spec, const StudyPlan& plan, MPI_Comm world, std::ostream& log) {
  long long missing = 0;
  std::string problem;
  if (rankOf(world) == 0) {
    try {
      std::vector<RunSummary> summaries;
      for (const StudyItem& item : plan.items) {
        const std::string file = summaryFileName(spec, item);
        if (!fs::exists(file)) {
          ++missing;
          continue;
        }
        summaries.push_back(readSummary(file));
      }
      const std::vector<GroupStatistics> groups = studyStatistics(summaries, plan.libraryLabels);
      writeStudyResult(spec.directory, summaries, groups, plan.libraryLabels);
      log << "study: statistics of " << summaries.size() << " of " << plan.items.size() << " items in " << spec.directory
          << "/study.h5 and summaries.csv\n";
      for (const GroupStatistics& g : groups) {
        char b[240];
        std::snprintf(b, sizeof b, "  %-8s %-14s %3d runs%s: P_max %.5g +- %.3g N, sigma_N %.4g +- %.3g MPa", g.geometry.c_str(),
                      g.kind.c_str(), g.used,
                      g.stopped + g.failed > 0 ? (" (" + std::to_string(g.completed) + " completed, " + std::to_string(g.stopped) + " stopped, " +
                                                 std::to_string(g.failed) + " failed)").c_str()
                                               : "",
                      g.peakLoad.mean, g.peakLoad.sd, 1e-6 * g.nominalStrength.mean, 1e-6 * g.nominalStrength.sd);
        log << b << "\n";
      }
      log << std::flush;
    } catch (const std::exception& e) {
      problem = e.what();
    }
  }
  const bool failed = rootSays(!problem.empty(), world);
  if (failed) throw std::runtime_error(problem.empty() ? "the study's statistics could not be written" : problem);
  MPI_Bcast(&missing, 1, MPI_LONG_LONG, 0, world);
  return static_cast<std::size_t>(missing);
}

}  // namespace mesofrac::study
