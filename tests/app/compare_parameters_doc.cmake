# Fails when doc/parameters.md differs from `mesofrac --print-parameters`.
# Regenerate with: tools/update-parameters-doc.sh
execute_process(COMMAND ${EXE} --print-parameters OUTPUT_VARIABLE printed RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "mesofrac --print-parameters failed")
endif()
file(READ ${DOC} doc)
string(FIND "${doc}" "${printed}" where)
if(where EQUAL -1)
  message(FATAL_ERROR "${DOC} is stale: run tools/update-parameters-doc.sh")
endif()
