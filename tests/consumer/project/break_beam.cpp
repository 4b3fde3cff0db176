// An outside program that breaks a beam through the installed mesofrac::run library: read a run
// input, validate it, run it on MPI_COMM_WORLD, and compare the history with the result file the
// command line (`mesofrac run`) wrote for the same input. No file is written.
//
//   mpirun -np 2 break_beam INPUT.yaml CLI_RESULT.h5
#include <mpi.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include <mesofrac/input/schema.hpp>
#include <mesofrac/io/hdf5_file.hpp>
#include <mesofrac/run/fracture_run.hpp>

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0, failures = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  {
    std::ifstream in(argv[1]);
    std::stringstream text;
    text << in.rdbuf();

    // The three calls: parse, validate, run.
    const Teuchos::ParameterList input = mesofrac::input::parseYaml(text.str(), argv[1]);
    const Teuchos::ParameterList effective = mesofrac::run::validateRunInput(input);
    const mesofrac::coupling::FractureRunResult result = mesofrac::run::runFracture(effective, MPI_COMM_WORLD);

    auto check = [&](bool ok, const std::string& what) {
      if (!ok) ++failures;
      if (rank == 0) std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
    };
    check(result.status == mesofrac::coupling::RunStatus::Completed, "the run completed: " + result.statusText());
    check(result.history.back().load < 0.3 * result.peakLoad, "it reached 30 % of its peak on the softening branch");
    const mesofrac::io::Hdf5File cli(argv[2], mesofrac::io::Hdf5File::Mode::ReadOnly);
    const auto step = cli.readDoubles("/history/step"), load = cli.readDoubles("/history/load"),
               cmod = cli.readDoubles("/history/cmod"), dissipated = cli.readDoubles("/history/dissipated_energy"),
               iterations = cli.readDoubles("/history/iterations");
    check(step.size() == result.history.size(), "as many steps as the command line's run (" + std::to_string(step.size()) + ")");
    double peak = 0;
    bool same = step.size() == result.history.size();
    for (std::size_t i = 0; same && i < step.size(); ++i) {
      const auto& h = result.history[i];
      same = h.step == step[i] && h.load == load[i] && h.cmod == cmod[i] && h.dissipatedEnergy == dissipated[i] &&
             h.iterations == iterations[i];
      peak = std::max(peak, load[i]);
    }
    check(same, "load, CMOD, dissipated energy and Newton iterations of every step equal the command line's bit for bit");
    check(result.peakLoad == peak, "the same peak load (" + std::to_string(result.peakLoad) + " N)");
  }
  MPI_Finalize();
  return failures == 0 ? 0 : 1;
}
