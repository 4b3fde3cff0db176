#include "mesofrac/study/root_input.hpp"

#include "mesofrac/input/input_error.hpp"
#include "mesofrac/io/regular_file.hpp"

namespace mesofrac::study {

std::string readInputText(const std::string& file, const std::string& keyPath, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string text;
  int opened = 1;
  if (rank == 0) {
    try {
      text = io::readRegularTextFile(file);
    } catch (const std::exception& e) {
      opened = 0;
      text = e.what();
    }
  }
  MPI_Bcast(&opened, 1, MPI_INT, 0, comm);
  long long n = static_cast<long long>(text.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  text.resize(static_cast<std::size_t>(n));
  MPI_Bcast(text.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  if (!opened) throw input::InputError(keyPath, "'" + file + "'", text);  // (the text is the reason)
  return text;
}

}  // namespace mesofrac::study
