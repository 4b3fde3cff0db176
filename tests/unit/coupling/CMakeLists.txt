add_executable(test_coupling_elastic_solver test_elastic_solver.cpp mpi_gtest_main.cpp)
target_link_libraries(test_coupling_elastic_solver PRIVATE mesofrac::coupling GTest::gtest MPI::MPI_CXX)
mesofrac_set_target_options(test_coupling_elastic_solver)
set_target_properties(test_coupling_elastic_solver PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
foreach(np 1 2)
  mesofrac_add_mpi_test(coupling_elastic_solver_np${np} NP ${np}
    COMMAND $<TARGET_FILE:test_coupling_elastic_solver> LABELS "unit;coupling")
endforeach()

add_executable(test_coupling_coupled_beam test_coupled_beam.cpp mpi_gtest_main.cpp)
target_link_libraries(test_coupling_coupled_beam PRIVATE mesofrac::coupling GTest::gtest MPI::MPI_CXX)
mesofrac_set_target_options(test_coupling_coupled_beam)
set_target_properties(test_coupling_coupled_beam PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
foreach(np 1 2)
  mesofrac_add_mpi_test(coupling_coupled_beam_np${np} NP ${np}
    COMMAND $<TARGET_FILE:test_coupling_coupled_beam> LABELS "unit;coupling")
endforeach()
