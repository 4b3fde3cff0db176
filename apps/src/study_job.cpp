#include "study_job.hpp"

#include <cstdio>
#include <map>

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/study/item_state.hpp"
#include "mesofrac/study/study_parameters.hpp"
#include "mesofrac/study/study_plan.hpp"
#include "mesofrac/study/study_runner.hpp"

namespace mesofrac::app {

namespace {

enum class StudyCommand { Run, List, Item, Aggregate };

struct StudyFlags {
  StudyCommand command = StudyCommand::Run;
  std::size_t item = 0;
};

StudyFlags parseFlags(const std::vector<std::string>& flags, std::size_t items) {
  StudyFlags f;
  if (flags.empty()) return f;
  const std::string& flag = flags[0];
  if (flag == "--list" && flags.size() == 1) f.command = StudyCommand::List;
  else if (flag == "--aggregate" && flags.size() == 1) f.command = StudyCommand::Aggregate;
  else if (flag == "--item" && flags.size() == 2) {
    f.command = StudyCommand::Item;
    std::size_t used = 0;
    long long n = -1;
    try {
      n = std::stoll(flags[1], &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != flags[1].size() || n < 0 || static_cast<std::size_t>(n) >= items)
      throw input::InputError("--item", "'" + flags[1] + "'",
                              "an item index 0.." + std::to_string(items == 0 ? 0 : items - 1) + " (mesofrac study FILE --list)");
    f.item = static_cast<std::size_t>(n);
  } else {
    throw input::InputError("'mesofrac study FILE.yaml' takes nothing more, or one of --list, --item N, --aggregate (got '" + flag + "'" +
                            (flags.size() > 1 ? " and more" : "") + ")");
  }
  return f;
}

}  // namespace

int runStudyJob(const Teuchos::ParameterList& effective, const std::vector<std::string>& flagArgs, const MpiContext& mpi,
                std::ostream& log) {
  const study::StudySpec spec = study::studySpecFromParameters(effective);
  const study::StudyPlan plan = study::planStudy(spec, mpi.comm);
  const StudyFlags flags = parseFlags(flagArgs, plan.items.size());
  if (flags.command == StudyCommand::List) {
    if (mpi.root()) {
      log << "# index name geometry seed library realization relative_cost state\n";
      std::map<study::ItemState::Kind, int> counts;
      for (const study::StudyItem& item : plan.items) {
        const study::ItemState state = study::itemState(spec, item);
        ++counts[state.kind];
        char b[64];
        std::snprintf(b, sizeof b, "%.3g", item.cost / plan.items.front().cost);
        log << item.index << " " << item.name << " " << item.geometry << " " << item.seed << " "
            << (item.library >= 0 ? plan.libraryLabels[static_cast<std::size_t>(item.library)] : std::string("-")) << " "
            << (item.library >= 0 ? std::to_string(item.realization) : std::string("-")) << " " << b << " " << state.word() << "\n";
      }
      using Kind = study::ItemState::Kind;
      log << "# " << counts[Kind::Completed] << " completed, " << counts[Kind::Stopped] << " stopped, " << counts[Kind::Failed]
          << " failed, " << counts[Kind::AtCheckpoint] << " with a checkpoint (under way or interrupted), " << counts[Kind::ToRun] << " to run\n";
    }
    return 0;
  }
  study::prepareStudyDirectory(spec, mpi.comm);
  if (flags.command == StudyCommand::Aggregate) {
    const std::size_t missing = study::aggregateStudy(spec, plan, mpi.comm, log);
    if (mpi.root() && missing > 0) log << "study: " << missing << " item(s) have no summary yet\n";
    return 0;
  }
  if (mpi.root()) {
    log << "study: " << plan.items.size() << " items (" << spec.geometries.size() << " geometries; " << spec.seeds.size()
        << " seeds; " << spec.libraries.size() + spec.fieldInputs.size() << " field libraries x " << spec.realizations
        << " realizations) in " << spec.directory;
    if (flags.command == StudyCommand::Item) log << "; item " << flags.item << " (" << plan.items[flags.item].name << ") alone";
    else log << "; " << std::max(1, mpi.size / spec.ranksPerRun) << " group(s) of " << spec.ranksPerRun << " rank(s)";
    log << "\n" << std::flush;
  }
  study::StudyRunOptions options;
  if (flags.command == StudyCommand::Item) options.onlyItem = flags.item;
  const study::StudyRunReport report = study::runStudy(spec, plan, mpi.comm, log, options);
  if (mpi.root())
    log << "study: ran " << report.ran << " item(s) (" << report.failed << " failed, " << report.stopped << " stopped), "
        << report.skipped << " done before\n";
  if (flags.command == StudyCommand::Run) {
    const std::size_t missing = study::aggregateStudy(spec, plan, mpi.comm, log);
    if (mpi.root() && missing > 0) log << "study: " << missing << " item(s) have no summary yet\n";
  }
  return report.failed > 0 ? 1 : 0;
}

}  // namespace mesofrac::app
