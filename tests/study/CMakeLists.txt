# End-to-end checks of `mesofrac study` on the tiny study (study_tiny.yaml: 8 runs of a few seconds), each
# a case of study_tests.py in its own directory under the build tree: 1 and 2 ranks give the same
# summaries (two runs at once, or each run on both), the statistics equal an independent computation, a killed study resumes to the same
# summaries, --item runs aggregate to the whole study, a failing item is recorded, bad input is refused.
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(driver ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/study_tests.py $<TARGET_FILE:mesofrac> ${CMAKE_CURRENT_SOURCE_DIR} ${work})
mesofrac_mpi_prefix(mpi2 2)
string(REPLACE ";" " " mpi2 "${mpi2}")

function(study_test name)
  cmake_parse_arguments(ARG "" "PROCESSORS" "ARGS;SETUP;REQUIRES" ${ARGN})
  add_test(NAME study_${name} COMMAND ${driver} ${ARG_ARGS})
  set_tests_properties(study_${name} PROPERTIES LABELS "app;study")
  if(ARG_PROCESSORS)
    set_tests_properties(study_${name} PROPERTIES PROCESSORS ${ARG_PROCESSORS})
  endif()
  if(ARG_SETUP)
    set_tests_properties(study_${name} PROPERTIES FIXTURES_SETUP "${ARG_SETUP}")
  endif()
  if(ARG_REQUIRES)
    set_tests_properties(study_${name} PROPERTIES FIXTURES_REQUIRED "${ARG_REQUIRES}")
  endif()
endfunction()

study_test(field ARGS field SETUP study_field)
study_test(np1 ARGS run np1 SETUP study_np1 REQUIRES study_field)
study_test(np2 ARGS run np2 --mpirun "${mpi2}" PROCESSORS 2 SETUP study_np2 REQUIRES study_field)
study_test(np2_shared ARGS run np2_shared --ranks-per-run=2 --mpirun "${mpi2}" PROCESSORS 2 SETUP study_np2_shared
           REQUIRES study_field)
study_test(np2_equals_np1 ARGS agree np2 np1 REQUIRES "study_np1;study_np2")
study_test(np2_shared_equals_np1 ARGS agree np2_shared np1 REQUIRES "study_np1;study_np2_shared")
study_test(statistics ARGS statistics np1 REQUIRES study_np1)
study_test(plot ARGS plot np1 ${MESOFRAC_BUILD_SHARE_DIR}/scripts REQUIRES study_np1)
study_test(resume ARGS resume REQUIRES "study_field;study_np1")
study_test(items ARGS items REQUIRES "study_field;study_np1")
study_test(failure ARGS failure REQUIRES study_field)
study_test(bad_input ARGS bad-input REQUIRES study_field)
study_test(identify ARGS identify REQUIRES study_field)
