// mesofrac: command-line entry point.
//
//   mesofrac field FILE.yaml        build a random-field library and evaluate it (HDF5 + XDMF + PNG)
//   mesofrac mesh FILE.yaml         build a specimen's meso-structure (HDF5 + XDMF + PNG)
//   mesofrac calibrate FILE.yaml    E_c and alpha for a target macroscopic E and nu
//   mesofrac run FILE.yaml          a fracture test of a beam (history, states, PNGs)
//   mesofrac study FILE.yaml        an ensemble of runs (summaries, statistics); --list, --item N, --aggregate
//   mesofrac identify FILE.yaml     material parameters from measured means (EVSB 2015 Eq. 8, NLopt)
//   mesofrac validate FILE.yaml     check an input file against the documented parameters
//   mesofrac plot RESULT.h5         PNG plots of a result file
//   mesofrac --print-parameters     every parameter with its default, rule and documentation
//
// Exit status: 0 success, 1 internal or I/O failure, 2 bad input (one message naming the key),
// 3 results written but the plot failed.
#include <mpi.h>

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "calibrate_job.hpp"
#include "deferred_actions.hpp"
#include "field_job.hpp"
#include "mesofrac/run/field_parameters.hpp"
#include "input_file.hpp"
#include "mesh_job.hpp"
#include "mesofrac/run/mesh_parameters.hpp"
#include "mesofrac/run/checkpoint_file.hpp"
#include "mesofrac/run/run_parameters.hpp"
#include "run_job.hpp"
#include "study_job.hpp"
#include "identify_job.hpp"
#include "mesofrac/identify/identification_parameters.hpp"
#include "mesofrac/study/study_plan.hpp"
#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/hdf5_file.hpp"
#include "mpi_context.hpp"
#include "scripts.hpp"

namespace {

using namespace mesofrac::app;

const char* kUsage =
    "usage: mesofrac <command> [arguments]\n"
    "  field FILE.yaml       build a field library and evaluate realizations (HDF5 + XDMF + PNG)\n"
    "  mesh FILE.yaml        build a specimen's grains, nodes and power tessellation (HDF5 + XDMF + PNG)\n"
    "  calibrate FILE.yaml   E_c and alpha of the discrete model for a target E and nu (on a prism)\n"
    "  run FILE.yaml         break a three-point-bend beam: self-weight, then CMOD/displacement/load control to the\n"
    "                        softening tail (HDF5 + XDMF + PNG)\n"
    "  run --restart CHECKPOINT.h5   continue a run from its last checkpoint (RESULT.checkpoint.h5)\n"
    "  study FILE.yaml [--list | --item N | --aggregate]   an ensemble of runs over geometries, grain seeds and\n"
    "                        random-field realizations: summaries, statistics (resumable)\n"
    "  identify FILE.yaml    f_t, G_t (E_c, alpha) that fit measured mean peak loads and areas (EVSB 2015 Eq. 8)\n"
    "  validate FILE.yaml    check an input file; prints the effective parameters\n"
    "  plot RESULT.h5 [--output PNG] [--z Z]   plot a result file (study results: A.h5 B.h5 --output STEM as one)\n"
    "  --print-parameters    print every input parameter with default, rule and documentation\n"
    "  --version             print the version\n";

// Reads FILE, checks that its Job is `job`, and runs it.
template <class Parse, class Run>
int commandJob(const std::string& job, const std::vector<std::string>& args, const MpiContext& mpi, Parse&& parse,
               Run&& run) {
  if (args.size() != 1) throw mesofrac::input::InputError("'mesofrac " + job + "' takes one input file");
  const Teuchos::ParameterList effective = readInputFile(args[0], mpi);
  if (effective.get<std::string>("Job") != job)
    throw mesofrac::input::InputError("mesofrac/Job", "'" + effective.get<std::string>("Job") + "'",
                                      "'mesofrac " + job + "' needs Job: " + job);
  return run(parse(effective), effective, mpi, std::cout);
}

// `mesofrac run --restart CHECKPOINT`: the input stored in the checkpoint, validated again.
int commandRestart(const std::vector<std::string>& args, const MpiContext& mpi) {
  if (args.size() != 2) throw mesofrac::input::InputError("'mesofrac run --restart' takes one checkpoint file");
  std::string text;
  if (mpi.root()) {
    try {
      text = mesofrac::run::checkpointInput(args[1]);
    } catch (const mesofrac::run::CheckpointError& e) {
      text = "!" + e.detail();
    } catch (const std::exception& e) {
      text = std::string("!cannot read the checkpoint '") + args[1] + "': " + e.what();
    }
  }
  mpi.broadcast(text);
  if (!text.empty() && text[0] == '!') throw mesofrac::input::InputError(text.substr(1));
  const Teuchos::ParameterList effective = readInputText(text, args[1]);
  return runRunJob(effective, text, mpi, std::cout, args[1]);
}

// `mesofrac run FILE`: like the other jobs, and the input text is kept for checkpoints.
int commandRun(const std::vector<std::string>& args, const MpiContext& mpi) {
  if (args.size() != 1) throw mesofrac::input::InputError("'mesofrac run' takes one input file (or --restart CHECKPOINT)");
  std::string text;
  const Teuchos::ParameterList effective = readInputFile(args[0], mpi, &text);
  if (effective.get<std::string>("Job") != "run")
    throw mesofrac::input::InputError("mesofrac/Job", "'" + effective.get<std::string>("Job") + "'", "'mesofrac run' needs Job: run");
  return runRunJob(effective, text, mpi, std::cout);
}

// `mesofrac study FILE [--list | --item N | --aggregate]`.
int commandStudy(const std::vector<std::string>& args, const MpiContext& mpi) {
  if (args.empty()) throw mesofrac::input::InputError("'mesofrac study' takes a study input file (Job: study)");
  const Teuchos::ParameterList effective = readInputFile(args[0], mpi);
  if (effective.get<std::string>("Job") != "study")
    throw mesofrac::input::InputError("mesofrac/Job", "'" + effective.get<std::string>("Job") + "'", "'mesofrac study' needs Job: study");
  return runStudyJob(effective, std::vector<std::string>(args.begin() + 1, args.end()), mpi, std::cout);
}

int commandValidate(const std::vector<std::string>& args, const MpiContext& mpi) {
  if (args.size() != 1) throw mesofrac::input::InputError("'mesofrac validate' takes one input file");
  const Teuchos::ParameterList effective = readInputFile(args[0], mpi);
  checkJobParameters(effective, mpi);
  if (mpi.root()) {
    std::cout << "# " << args[0] << " is valid. Effective parameters (defaults filled in):\n"
              << mesofrac::input::toYaml(effective);
  }
  return 0;
}

int commandPlot(const std::vector<std::string>& args, const MpiContext& mpi) {
  if (args.empty()) throw mesofrac::input::InputError("'mesofrac plot' takes a result file");
  if (mpi.root()) deferAfterFinalize([args]() { return runScript("mesofrac_plot.py", args); });
  return 0;
}

int dispatch(const std::vector<std::string>& argv, const MpiContext& mpi) {
  if (argv.empty() || argv[0] == "--help" || argv[0] == "-h") {
    if (mpi.root()) std::cout << kUsage;
    return argv.empty() ? 2 : 0;
  }
  const std::string& command = argv[0];
  const std::vector<std::string> args(argv.begin() + 1, argv.end());
  if (command == "--version") {
    if (mpi.root()) std::cout << "mesofrac " << MESOFRAC_VERSION << "\n";
    return 0;
  }
  if (command == "--print-parameters") {
    if (mpi.root()) inputSchema().printDocumentation(std::cout);
    return 0;
  }
  if (command == "field") return commandJob("field", args, mpi, mesofrac::run::fieldJobFromParameters, runFieldJob);
  if (command == "mesh") return commandJob("mesh", args, mpi, mesofrac::run::meshJobFromParameters, runMeshJob);
  if (command == "calibrate") return commandJob("calibrate", args, mpi, calibrateJobFromParameters, runCalibrateJob);
  if (command == "run" && !args.empty() && args[0] == "--restart") return commandRestart(args, mpi);
  if (command == "run") return commandRun(args, mpi);
  if (command == "study") return commandStudy(args, mpi);
  if (command == "identify") return commandJob("identify", args, mpi, [](const Teuchos::ParameterList& p) { return &p; },
                                               [](const Teuchos::ParameterList*, const Teuchos::ParameterList& e, const MpiContext& m,
                                                  std::ostream& log) { return runIdentifyJob(e, m, log); });
  if (command == "validate") return commandValidate(args, mpi);
  if (command == "plot") return commandPlot(args, mpi);
  throw mesofrac::input::InputError("unknown command '" + command +
                                    "' (allowed: field, mesh, calibrate, run, study, identify, validate, plot, --print-parameters, --version, --help)");
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int status = 0;
  {
    const MpiContext mpi = MpiContext::world();
    const std::vector<std::string> args(argv + 1, argv + argc);
    try {
      status = dispatch(args, mpi);
    } catch (const mesofrac::input::InputError& e) {
      // Input errors are raised identically on every rank: rank 0 reports.
      if (mpi.root()) std::cerr << "mesofrac: " << e.what() << "\n";
      status = 2;
    } catch (const mesofrac::io::OutputError& e) {
      // A file that could not be written, known to every rank of its communicator: reported once.
      // When other ranks may wait elsewhere (another group of a study), all are stopped.
      if (e.reports()) std::cerr << "mesofrac: error: " << mesofrac::input::printableLine(e.what()) << "\n" << std::flush;
      if (mpi.size > 1 && !e.everyRank()) {
        if (e.reports()) MPI_Abort(MPI_COMM_WORLD, 1);
        MPI_Barrier(MPI_COMM_WORLD);  // waits for the reporting rank's abort, which ends this rank too
      }
      status = 1;
    } catch (const std::exception& e) {
      // An error of one rank: the others may wait in a collective, so all are stopped (on one
      // rank there is no one to stop, and MPI_Abort would add Open MPI's noise to the message).
      std::cerr << "mesofrac: error" << (mpi.size > 1 ? " on rank " + std::to_string(mpi.rank) : std::string()) << ": "
                << mesofrac::input::printableLine(e.what()) << "\n";
      if (mpi.size > 1) MPI_Abort(MPI_COMM_WORLD, 1);
      status = 1;
    }
  }
  MPI_Finalize();
  std::cout.flush();
  const int deferred = runDeferredActions();
  return status != 0 ? status : deferred;
}
