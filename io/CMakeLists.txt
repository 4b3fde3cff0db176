mesofrac_add_library(io
  SOURCES src/hdf5_file.cpp src/atomic_output.cpp src/xdmf_writer.cpp src/regular_file.cpp
  PUBLIC_DEPS mesofrac_hdf5)
