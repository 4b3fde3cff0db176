# The assembled model and its Trilinos solvers. Only src/linear_system.cpp, src/direct_solver.cpp and src/bordered_krylov.cpp see Trilinos solver
# headers (and KLU2's macros): it must not include CGAL.
find_package(Trilinos REQUIRED COMPONENTS Teuchos Tpetra Belos Ifpack2 MueLu Amesos2 ShyLU_NodeTacho Stratimikos Thyra ThyraTpetraAdapters NOX)
if(NOT TARGET mesofrac_trilinos)
  add_library(mesofrac_trilinos INTERFACE)
  target_include_directories(mesofrac_trilinos SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
  target_link_libraries(mesofrac_trilinos INTERFACE ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES} MPI::MPI_CXX)
endif()
mesofrac_add_library(coupling
  SOURCES src/stiffness_model.cpp src/discrete_model.cpp src/coupled_beam_model.cpp src/beam_loading.cpp src/dof_layout.cpp src/linear_system.cpp src/direct_solver.cpp src/sparse_cholesky.cpp src/fill_reducing_order.cpp src/factor_cost.cpp src/elastic_solver.cpp src/elastic_identification.cpp src/fracture_model.cpp src/bordered_vector.cpp src/bordered_group.cpp src/path_following.cpp src/bordered_krylov.cpp
          src/step_size_rule.cpp src/band_edge_check.cpp src/fracture_run_settings.cpp src/beam_instruments.cpp src/fracture_analysis.cpp
  PUBLIC_DEPS mesofrac::core MPI::MPI_CXX)
# METIS orders the Cholesky factors (src/fill_reducing_order.cpp); Trilinos itself links Scotch.
find_path(METIS_INCLUDE_DIR metis.h REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
target_include_directories(mesofrac_coupling SYSTEM PRIVATE ${METIS_INCLUDE_DIR})
target_link_libraries(mesofrac_coupling PRIVATE mesofrac_trilinos ${METIS_LIBRARY})
