# expect_ok(COMMAND...): runs the command, fails the test unless it exits 0; leaves its stdout in `out`.
function(expect_ok)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN} exited ${rc}: ${out} ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()
