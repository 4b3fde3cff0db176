# Studies: ensembles of fracture runs over geometries, grain seeds and random-field realizations,
# run in-process through run::runFracture on sub-communicators, each kept as a small summary,
# and the statistics over them. No Trilinos solver header here.
mesofrac_add_library(study
  SOURCES src/study_parameters.cpp src/study_plan.cpp src/run_summary.cpp src/summary_file.cpp src/study_statistics.cpp
          src/study_runner.cpp src/group_error_agreement.cpp src/shared_item_queue.cpp src/root_input.cpp
          src/item_state.cpp
  PUBLIC_DEPS mesofrac::run mesofrac::coupling mesofrac::core mesofrac::input mesofrac::io mesofrac::stochastic MPI::MPI_CXX)
