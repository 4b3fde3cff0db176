# Identification of material parameters from measured means (EVSB 2015 Eq. 8): ensembles of runs
# planned as a study's, fitted by NLopt's derivative-free optimizers (libnlopt-cxx-dev).
mesofrac_add_library(identify
  SOURCES src/identification_parameters.cpp src/measured_means.cpp src/identification.cpp
  PUBLIC_DEPS mesofrac::study mesofrac::run mesofrac::input mesofrac::io MPI::MPI_CXX)
target_link_libraries(mesofrac_identify PRIVATE NLopt::nlopt_cxx)
