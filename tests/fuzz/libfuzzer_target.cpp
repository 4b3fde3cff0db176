// The libFuzzer entry points (clang -fsanitize=fuzzer): one input text per call.
#include <mpi.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "input_check.hpp"

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  mesofrac::fuzz::checkInput(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
