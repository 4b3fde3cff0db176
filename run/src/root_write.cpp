#include "mesofrac/run/root_write.hpp"

#include <stdexcept>
#include <string>

#include "mesofrac/io/hdf5_file.hpp"

namespace mesofrac::run {

void writeOnRoot(MPI_Comm comm, const std::function<void()>& write) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int outcome = 0;  // 0 written, 1 an output error, 2 another error
  std::string message;
  if (rank == 0) {
    try {
      write();
    } catch (const io::OutputError& e) {
      outcome = 1;
      message = e.what();
    } catch (const std::exception& e) {
      outcome = 2;
      message = e.what();
    }
  }
  MPI_Bcast(&outcome, 1, MPI_INT, 0, comm);
  if (outcome == 0) return;
  long long n = static_cast<long long>(message.size());
  MPI_Bcast(&n, 1, MPI_LONG_LONG, 0, comm);
  message.resize(static_cast<std::size_t>(n));
  MPI_Bcast(message.data(), static_cast<int>(n), MPI_CHAR, 0, comm);
  int size = 0, worldSize = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_size(MPI_COMM_WORLD, &worldSize);
  if (outcome == 1) throw io::OutputError(message, rank == 0, size == worldSize);
  throw std::runtime_error(message);
}

}  // namespace mesofrac::run
