#include "output_files.hpp"

#include <unistd.h>

#include <ostream>
#include <stdexcept>

#include "deferred_actions.hpp"
#include "mesofrac/input/input_error.hpp"
#include "scripts.hpp"

namespace mesofrac::app {

void requireWritableDirectory(const std::string& file, const std::string& keyPath, const MpiContext& mpi) {
  std::string problem;
  if (mpi.root()) {
    const auto slash = file.find_last_of('/');
    const std::string dir = slash == std::string::npos ? "." : file.substr(0, slash + (slash == 0));
    if (::access(dir.c_str(), W_OK) != 0) problem = "the directory '" + dir + "' does not exist or is not writable";
  }
  mpi.broadcast(problem);
  if (!problem.empty()) throw input::InputError(keyPath, "'" + file + "'", problem);
}

void deferPlot(const std::string& result, const std::string& png, double z, std::ostream& log) {
  const std::string zText = std::to_string(z);
  // Plotting forks a Python process: done after MPI_Finalize. The script reports the PNG it wrote.
  deferAfterFinalize([result, png, zText, &log]() {
    int rc = 0;
    try {
      rc = runScript("mesofrac_plot.py", {result, "--output", png, "--z", zText});
    } catch (const std::exception& e) {  // after MPI_Finalize nothing else would catch it
      log << "mesofrac: warning: no plot: " << e.what() << "; " << result << " is complete\n";
      return 3;
    }
    if (rc != 0) {
      log << "mesofrac: warning: the plot script failed (status " << rc << "); " << result << " is complete\n";
      return 3;
    }
    return 0;
  });
}

}  // namespace mesofrac::app
