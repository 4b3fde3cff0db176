# Runs a command that must fail on bad input: exit status 2, one error message matching
# EXPECT (a regular expression), and no output file (OUTPUT) left behind.
#   cmake -DCOMMAND="a|b|c" -DEXPECT=regex -DOUTPUT=file -DWORKDIR=dir -P run_expect_failure.cmake
# (arguments separated by '|', which survives ctest's argument passing unchanged)
string(REPLACE "|" ";" COMMAND "${COMMAND}")
file(REMOVE "${WORKDIR}/${OUTPUT}")
execute_process(COMMAND ${COMMAND} WORKING_DIRECTORY "${WORKDIR}"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 2)
  message(FATAL_ERROR "expected exit status 2, got '${status}'\nstdout: ${out}\nstderr: ${err}")
endif()
if(NOT err MATCHES "${EXPECT}")
  message(FATAL_ERROR "the error message does not match '${EXPECT}':\n${err}")
endif()
# One line from mesofrac (mpirun may add its own report of the non-zero exit).
string(REGEX MATCHALL "(^|\n)mesofrac:" lines "${err}")
list(LENGTH lines count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one line of error from mesofrac, got ${count}:\n${err}")
endif()
if(OUTPUT AND EXISTS "${WORKDIR}/${OUTPUT}")
  message(FATAL_ERROR "the output file '${OUTPUT}' was written despite the error")
endif()
file(GLOB partial "${WORKDIR}/*.partial.*")
if(partial)
  message(FATAL_ERROR "temporary files were left behind: ${partial}")
endif()
message(STATUS "failed as expected: ${err}")
