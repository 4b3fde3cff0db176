# Test registration helpers: one place that knows how tests are run.

# mesofrac_add_unit_test(NAME SOURCE [LIBS ...] [LABELS ...])
# A GoogleTest executable run as one ctest test.
function(mesofrac_add_unit_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS;LABELS" ${ARGN})
  add_executable(test_${name} ${source})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBS} GTest::gtest_main)
  mesofrac_set_target_options(test_${name})
  set_target_properties(test_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/tests")
  add_test(NAME ${name} COMMAND test_${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
endfunction()

# The mpirun prefix for NP ranks. CI runs as root (Open MPI refuses without
# --allow-run-as-root) on 2 cores (--oversubscribe for more ranks than cores).
function(mesofrac_mpi_prefix out np)
  set(${out} ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --allow-run-as-root --oversubscribe
      ${MPIEXEC_PREFLAGS} PARENT_SCOPE)
endfunction()

# mesofrac_add_mpi_test(NAME NP n COMMAND ... [WORKING_DIRECTORY dir] [LABELS ...] [FIXTURES_SETUP ...]
#                       [FIXTURES_REQUIRED ...])
function(mesofrac_add_mpi_test name)
  cmake_parse_arguments(ARG "" "NP;WORKING_DIRECTORY" "COMMAND;LABELS;FIXTURES_SETUP;FIXTURES_REQUIRED" ${ARGN})
  mesofrac_mpi_prefix(prefix ${ARG_NP})
  if(NOT ARG_WORKING_DIRECTORY)
    set(ARG_WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  endif()
  add_test(NAME ${name} COMMAND ${prefix} ${ARG_COMMAND} WORKING_DIRECTORY "${ARG_WORKING_DIRECTORY}")
  set_tests_properties(${name} PROPERTIES PROCESSORS ${ARG_NP} LABELS "mpi;${ARG_LABELS}")
  if(ARG_FIXTURES_SETUP)
    set_tests_properties(${name} PROPERTIES FIXTURES_SETUP "${ARG_FIXTURES_SETUP}")
  endif()
  if(ARG_FIXTURES_REQUIRED)
    set_tests_properties(${name} PROPERTIES FIXTURES_REQUIRED "${ARG_FIXTURES_REQUIRED}")
  endif()
endfunction()
