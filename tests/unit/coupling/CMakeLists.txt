foreach(name elastic_solver coupled_beam beam_loading fracture_beam linear_system interface_contacts root_errors)
  add_executable(test_coupling_${name} test_${name}.cpp mpi_gtest_main.cpp)
  target_link_libraries(test_coupling_${name} PRIVATE mesofrac::coupling GTest::gtest MPI::MPI_CXX)
  mesofrac_set_target_options(test_coupling_${name})
  set_target_properties(test_coupling_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  foreach(np 1 2)
    mesofrac_add_mpi_test(coupling_${name}_np${np} NP ${np}
      COMMAND $<TARGET_FILE:test_coupling_${name}> LABELS "unit;coupling")
  endforeach()
endforeach()


# Rank 0's errors in collective work (coupling/src/root_errors.hpp), internal.
target_include_directories(test_coupling_root_errors PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")
# A broken version deadlocks rather than fails: a short limit makes that a quick failure.
set_tests_properties(coupling_root_errors_np1 coupling_root_errors_np2 PROPERTIES TIMEOUT 60)

# The factor-cost estimate is internal to the library: its header is in coupling/src.
mesofrac_add_unit_test(coupling_factor_cost test_factor_cost.cpp LIBS mesofrac::coupling LABELS "unit;coupling")
target_include_directories(test_coupling_factor_cost PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")

# The stall rule of the tangent's Newton attempts, internal as well.
mesofrac_add_unit_test(coupling_stall_detector test_stall_detector.cpp LIBS mesofrac::coupling LABELS "unit;coupling")
target_include_directories(test_coupling_stall_detector PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")

# The inexact Newton tolerances, internal as well.
mesofrac_add_unit_test(coupling_forcing_terms test_forcing_terms.cpp LIBS mesofrac::coupling LABELS "unit;coupling")
target_include_directories(test_coupling_forcing_terms PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")

# The secant test of energy release steps, internal as well.
mesofrac_add_unit_test(coupling_secant_jump test_secant_jump.cpp LIBS mesofrac::coupling LABELS "unit;coupling")
target_include_directories(test_coupling_secant_jump PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")

# The step-size rule of a fracture run (increments, cut-backs, the switch to energy release control).
mesofrac_add_unit_test(coupling_step_size_rule test_step_size_rule.cpp LIBS mesofrac::coupling LABELS "unit;coupling")

# The sparse Cholesky factors (decoupled rows, single precision), internal as well.
mesofrac_add_unit_test(coupling_sparse_cholesky test_sparse_cholesky.cpp LIBS mesofrac::coupling mesofrac_trilinos LABELS "unit;coupling")
target_include_directories(test_coupling_sparse_cholesky PRIVATE "${PROJECT_SOURCE_DIR}/coupling/src")
