# A solution that misses a customer and claims a wrong cost must be rejected with reasons.
file(WRITE ${WORK}/bad.sol "Route #1: 1 2 3\nCost 5\n")
execute_process(COMMAND ${AILS} check-solution ${INSTANCE} ${WORK}/bad.sol RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 1 OR NOT out MATCHES "is not visited" OR NOT out MATCHES "claimed cost")
  message(FATAL_ERROR "expected rejection, got ${rc}: ${out}")
endif()
