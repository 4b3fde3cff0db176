# Unit tests of mesofrac::run: the run's input schema and its translation, the random-field multipliers.
mesofrac_add_unit_test(run_facet_field test_facet_field.cpp LIBS mesofrac::run LABELS "unit;run")
add_executable(test_run_defaults test_run_defaults.cpp)
target_link_libraries(test_run_defaults PRIVATE mesofrac::run GTest::gtest MPI::MPI_CXX)
mesofrac_set_target_options(test_run_defaults)
set_target_properties(test_run_defaults PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
mesofrac_add_mpi_test(run_defaults NP 1 COMMAND $<TARGET_FILE:test_run_defaults> LABELS "unit;run")
