execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instance X-n148-k46 --instances-dir ${DIR}
                        --iterations 100 --seeds 1,2 --jobs 2 --csv ${WORK}/bench.csv --svg-dir ${WORK}/curves
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
if(NOT rc EQUAL 0 OR NOT out MATCHES "4 of 4 runs feasible and checked" OR NOT out MATCHES "\\*\\*average\\*\\*"
   OR NOT out MATCHES "\\| X-n101-k25 \\| 101 \\| 1 \\| 27591 \\|")
  message(FATAL_ERROR "bench exited ${rc}: ${out}")
endif()
if(NOT EXISTS ${WORK}/curves/X-n148-k46.svg)
  message(FATAL_ERROR "no convergence plot")
endif()
# A curve per seed on a log time axis, the legend with each seed's final gap.
file(READ ${WORK}/curves/X-n148-k46.svg svg)
string(REGEX MATCHALL "class='curve'" curves "${svg}")
list(LENGTH curves drawn)
if(NOT drawn EQUAL 2 OR NOT svg MATCHES "seconds \\(log scale\\)" OR NOT svg MATCHES "seed 2 \\(final [0-9]+\\.[0-9]+ %\\)")
  message(FATAL_ERROR "the convergence plot lacks its curves, log axis or legend: ${svg}")
endif()
