# Two arms side by side on X-n101-k25 (1.01 s a run, seeds 1 and 2), `solve` and `build` (the
# same binary named by its path, as another commit's build would be), then --resume
# (nothing left to run), --from-csv (the same report) and a resume under another budget (refused);
# then an iteration budget: two arms that are the same solver give the same solutions, pair by pair.
set(csv ${WORK}/side.csv)
file(REMOVE ${csv})
set(arms --arm both=solve "--arm" "conc=build:${AILS}:--ruin concentric")
execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --factor 0.01 --seeds 1,2 ${arms}
                        --csv ${csv}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\\| X-n101-k25 \\| 1.01 \\| [0-9]+\\.[0-9]+ \\| [0-9]+\\.[0-9]+ \\|"
   OR NOT out MATCHES "\\| conc \\| 2 \\| [+-][0-9]+\\.[0-9]+ \\| \\[[+-][0-9.]+, [+-][0-9.]+\\] \\| [0-2] / [0-2] / [0-2] \\| "
   OR NOT out MATCHES "\\| both \\| 2 \\| 2 \\| 2 \\| [1-9][0-9]* \\|" OR NOT out MATCHES "4 of 4 runs gave a solution\\.")
  message(FATAL_ERROR "side by side exited ${rc}:\n${out}\n${err}")
endif()

file(STRINGS ${csv} lines)
list(LENGTH lines count)
list(GET lines 0 header)
if(NOT count EQUAL 5 OR NOT header STREQUAL
   "arm,instance,seed,budget,budget_unit,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,note")
  message(FATAL_ERROR "bad CSV:\n${lines}")
endif()
foreach(arm both conc)
  foreach(seed 1 2)
    if(NOT lines MATCHES "${arm},X-n101-k25,${seed},1.01,s,[0-9]+,[0-9.]+,1,1,[0-9.]+,[0-9]+,[0-9.]+,ok,")
      message(FATAL_ERROR "no checked run of ${arm} with seed ${seed}:\n${lines}")
    endif()
  endforeach()
endforeach()
if(lines MATCHES "${DIR}")
  message(FATAL_ERROR "a machine path in the CSV:\n${lines}")
endif()

execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --factor 0.01 --seeds 1,2 ${arms}
                        --resume ${csv}
                RESULT_VARIABLE rc OUTPUT_VARIABLE resumed ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT err MATCHES "steps to run 0 \\(done before 2\\)" OR NOT resumed STREQUAL out)
  message(FATAL_ERROR "resume exited ${rc}:\n${resumed}\n${err}")
endif()

execute_process(COMMAND ${AILS} bench --from-csv ${csv} RESULT_VARIABLE rc OUTPUT_VARIABLE printed)
string(REGEX REPLACE "^### [^\n]*\n" "" body "${out}")
string(REGEX REPLACE "^### [^\n]*\n" "" printedBody "${printed}")
if(NOT rc EQUAL 0 OR NOT printed MATCHES "^### side.csv\n" OR NOT printedBody STREQUAL body)
  message(FATAL_ERROR "from-csv exited ${rc}:\n${printed}")
endif()

execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --factor 0.02 --seeds 1,2 ${arms}
                        --resume ${csv}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "was run with a budget of 1.01 s, this comparison gives it 2.02 s")
  message(FATAL_ERROR "resume under another budget exited ${rc}: ${err}")
endif()

execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --factor 0.01 --seeds 1
                        --arm both=solve --arm old=build:${WORK}/no-such-ails
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--arm old: .*no-such-ails is not a file")
  message(FATAL_ERROR "a missing build exited ${rc}: ${err}")
endif()

# An iteration budget: 2 x 100 customers = 200 iterations a run, whatever the machine's speed, so the
# same solver in two arms gives the same solutions.
set(icsv ${WORK}/side-iterations.csv)
file(REMOVE ${icsv})
execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --iterations-per-customer 2
                        --seeds 1,2 --arm both=solve --arm again=build:${AILS} --csv ${icsv}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "side by side: 2 x n iterations \\(n customers\\), seeds 1 2;"
   OR NOT out MATCHES "\\| instance \\| budget \\(iterations\\) \\|" OR NOT out MATCHES "\\| X-n101-k25 \\| 200 \\|"
   OR NOT out MATCHES "\\| again \\| 2 \\| \\+0.000 \\| \\[\\+0.000, \\+0.000\\] \\| 0 / 2 / 0 \\| 1 \\(all ties\\) \\|")
  message(FATAL_ERROR "an iteration-budgeted comparison exited ${rc}:\n${out}\n${err}")
endif()
file(STRINGS ${icsv} lines)
foreach(arm both again)
  foreach(seed 1 2)
    if(NOT lines MATCHES "${arm},X-n101-k25,${seed},200,iterations,[0-9]+,[0-9.]+,1,1,[0-9.]+,200,[0-9.]+,ok,")
      message(FATAL_ERROR "no checked 200-iteration run of ${arm} with seed ${seed}:\n${lines}")
    endif()
  endforeach()
endforeach()

execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --factor 0.01 --seeds 1,2
                        --arm both=solve --arm again=build:${AILS} --resume ${icsv}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "was run with a budget of 200 iterations, this comparison gives it 1.01 s")
  message(FATAL_ERROR "resume of an iteration budget under a time budget exited ${rc}: ${err}")
endif()

execute_process(COMMAND ${AILS} bench --instance X-n101-k25 --instances-dir ${DIR} --iterations 100 --seeds 1
                        --arm ails2=ails2:${WORK} --arm ours=solve
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 2 OR NOT err MATCHES "--arm ails2: AILS-II's run.sh takes a time limit only")
  message(FATAL_ERROR "AILS-II under an iteration budget exited ${rc}: ${err}")
endif()
