# Fracture runs from input parameter lists: the run's input schema and its translation into
# coupling's typed settings, the random-field multipliers, the result and checkpoint files, and
# the entry point runFracture. No Trilinos solver header here (they stay inside coupling).
mesofrac_add_library(run
  SOURCES src/output_spec.cpp src/field_parameters.cpp src/field_library_file.cpp src/mesh_parameters.cpp src/run_parameters.cpp src/facet_field.cpp src/meso_output.cpp
          src/result_file.cpp src/checkpoint_file.cpp src/root_write.cpp src/fracture_run.cpp
  PUBLIC_DEPS mesofrac::coupling mesofrac::core mesofrac::input mesofrac::io mesofrac::stochastic MPI::MPI_CXX)
