#include "mesofrac/study/root_input.hpp"

#include <fstream>
#include <sstream>

#include "mesofrac/input/input_error.hpp"

namespace mesofrac::study {

std::string readInputText(const std::string& file, const std::string& keyPath, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  int opened = 1;
  if (rank == 0) {
    std::ifstream in(file);
    opened = in ? 1 : 0;
    std::ostringstream s;
    if (in) s << in.rdbuf();
    text = s.str();
  }
  MPI_Bcast(&opened, 1, MPI_INT, 0, comm);
  if (!opened) throw input::InputError(keyPath, "'" + file + "'", "the file cannot be opened");
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  return text;
}

}  // namespace mesofrac::study
