# `ails evolve` from the command line: a tiny offline run configured by TOML,
# its report and plot, the export checked by ails-dsl, resume of a finished
# run, and clear errors for misuse.
set(ARCHIVE ${WORK}/cli-evolve.sqlite)
foreach(name cli-evolve vote ops noinstance)
  file(REMOVE ${WORK}/${name}.sqlite ${WORK}/${name}.sqlite-wal ${WORK}/${name}.sqlite-shm)
endforeach()
file(REMOVE_RECURSE ${WORK}/evolved)
file(WRITE ${WORK}/evolve.toml "[evolve]\npopulation = 4\ngenerations = 1\noffspring-per-operator = 1\niterations = 40\ninstance = [\"X-n101-k25\"]\ninstances-dir = \"${DIR}\"\nquiet = true\n")

include(${CMAKE_CURRENT_LIST_DIR}/ExpectCommand.cmake)

function(expect_error pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}: expected exit 2 and '${pattern}', got ${rc}: ${out} ${err}")
  endif()
endfunction()

expect_ok(${AILS} evolve --config ${WORK}/evolve.toml --archive ${ARCHIVE})
if(NOT out MATCHES "8 candidates: " OR NOT out MATCHES "best: #")
  message(FATAL_ERROR "unexpected summary: ${out}")
endif()
# The bundled folder lacks the validation protocol's instances: the run says so and ends well.
if(NOT out MATCHES "validation skipped: instance X-n125-k30 not found")
  message(FATAL_ERROR "the end of the run does not say why it did not validate: ${out}")
endif()

expect_ok(${AILS} evolve report ${ARCHIVE} --svg ${WORK}/evolution.svg)
foreach(part "## Population per generation" "\\| 1 \\| [1-4] \\|" "## Operators" "\\| O4 \\|" "candidates settled per CPU-hour")
  if(NOT out MATCHES "${part}")
    message(FATAL_ERROR "report lacks '${part}': ${out}")
  endif()
endforeach()
file(READ ${WORK}/evolution.svg svg)
if(NOT svg MATCHES "<svg" OR NOT svg MATCHES "best evaluated so far")
  message(FATAL_ERROR "no convergence plot")
endif()
# One marker per candidate, whatever became of it.
string(REGEX MATCH "([0-9]+) candidates:" made "${out}")
set(made ${CMAKE_MATCH_1})
string(REGEX MATCHALL "class='candidate " markers "${svg}")
list(LENGTH markers drawn)
if(NOT made OR NOT drawn EQUAL made)
  message(FATAL_ERROR "the plot draws ${drawn} candidates, the report counts '${made}'")
endif()

# The validation stage on the instance the run did not train on, and what report and export make of it.
expect_ok(${AILS} evolve validate ${ARCHIVE} --instances-dir ${DIR} --instance X-n148-k46 --seeds 1,2 --top 2
          --iterations-per-customer 1 -q)
foreach(part "## Validation" "1 instances the training did not see \\(X-n148-k46\\)" "seed \\(reference\\)"
        "against each seed over the 2 blocks")
  if(NOT out MATCHES "${part}")
    message(FATAL_ERROR "validate printed no '${part}': ${out}")
  endif()
endforeach()
expect_ok(${AILS} evolve report ${ARCHIVE})
if(NOT out MATCHES "## Validation")
  message(FATAL_ERROR "report lacks the stored validation: ${out}")
endif()
expect_error("only 2 candidates ran every validation block" ${AILS} evolve fidelity ${ARCHIVE})
expect_ok(${AILS} evolve validate ${ARCHIVE} --instances-dir ${DIR} --instance X-n148-k46 --seeds 1,2 --top 5
          --iterations-per-customer 1 --alpha 0 -q)
set(FIDELITY ${WORK}/cli-fidelity.sqlite)
file(REMOVE ${FIDELITY} ${FIDELITY}-wal ${FIDELITY}-shm)
expect_ok(${AILS} evolve --replay ${ARCHIVE} --archive ${FIDELITY} --instances-dir ${DIR} --iterations-per-customer 0.3
          --no-validate --quiet)
expect_ok(${AILS} evolve fidelity ${ARCHIVE} ${FIDELITY})
foreach(part "Training rank against validation rank \\(4 candidates" "40 iterations, 1 instances x 2 seeds \\| 4 \\|"
        "0.3 x n iterations, 1 instances x 2 seeds \\| 4 \\|")
  if(NOT out MATCHES "${part}")
    message(FATAL_ERROR "fidelity printed no '${part}': ${out}")
  endif()
endforeach()
expect_error("X-n101-k25 is a training instance" ${AILS} evolve validate ${ARCHIVE} --instances-dir ${DIR}
             --instance X-n101-k25)
expect_ok(${AILS} evolve export ${ARCHIVE} --top 2 --out ${WORK}/evolved)
if(NOT out MATCHES "validated mean gap: ")
  message(FATAL_ERROR "export does not rank by the validation: ${out}")
endif()
file(GLOB exported ${WORK}/evolved/rank*.rh)
list(LENGTH exported count)
if(NOT count EQUAL 2)
  message(FATAL_ERROR "expected 2 exported heuristics, got ${exported}")
endif()
expect_ok(${DSL} check ${exported})
list(GET exported 0 first)
expect_ok(${AILS} solve ${DIR}/X-n101-k25.vrp --iterations 50 --ruin ${first} -q --json)

# A finished run resumes to nothing new (the archive names its instances
# relative to the instances folder, which is given again).
expect_ok(${AILS} evolve --archive ${ARCHIVE} --resume --instances-dir ${DIR} --quiet)
if(NOT out MATCHES "8 candidates: ")
  message(FATAL_ERROR "resume changed the run: ${out}")
endif()

expect_error("already there" ${AILS} evolve --config ${WORK}/evolve.toml --archive ${ARCHIVE})
expect_error("no archive there" ${AILS} evolve --archive ${WORK}/missing.sqlite --resume)
expect_error("needs an LLM" ${AILS} evolve --config ${WORK}/evolve.toml --archive ${WORK}/vote.sqlite --prescreen-votes 3)
expect_error("unknown operator O7" ${AILS} evolve --config ${WORK}/evolve.toml --archive ${WORK}/ops.sqlite --operators O1,O7)
expect_error("not found" ${AILS} evolve --archive ${WORK}/noinstance.sqlite --instance X-n9-k1 --instances-dir ${DIR})
expect_error("unknown protocol Q99" ${AILS} evolve --archive ${WORK}/noinstance.sqlite --protocol Q99 --instances-dir ${DIR})
# A refused start leaves no archive behind.
foreach(name vote ops noinstance)
  if(EXISTS ${WORK}/${name}.sqlite)
    message(FATAL_ERROR "a failed start left ${name}.sqlite")
  endif()
endforeach()

# A replay of an offline run repeats it exactly.
set(REPLAY ${WORK}/cli-replay.sqlite)
file(REMOVE ${REPLAY} ${REPLAY}-wal ${REPLAY}-shm)
expect_ok(${AILS} evolve report ${ARCHIVE})
set(original "${out}")
expect_ok(${AILS} evolve --replay ${ARCHIVE} --archive ${REPLAY} --instances-dir ${DIR} --quiet)
expect_ok(${AILS} evolve report ${REPLAY})
string(REGEX REPLACE "archive: [^\n]*\n" "" original "${original}")
string(REGEX REPLACE "\n## Validation.*" "" original "${original}")  # the original was validated since
string(REGEX REPLACE "archive: [^\n]*\n" "" replayed "${out}")
string(REGEX REPLACE "[0-9.]+ CPU-hours|[0-9.]+ h over|per CPU-hour: [0-9.]+ \\(fully evaluated: [0-9.]+\\)|\\| [0-9.]+ \\|\n" "" original "${original}")
string(REGEX REPLACE "[0-9.]+ CPU-hours|[0-9.]+ h over|per CPU-hour: [0-9.]+ \\(fully evaluated: [0-9.]+\\)|\\| [0-9.]+ \\|\n" "" replayed "${replayed}")
if(NOT original STREQUAL replayed)
  message(FATAL_ERROR "the replay differs:\n${original}\n---\n${replayed}")
endif()

# --resume with more generations extends a finished run; fewer is refused.
expect_ok(${AILS} evolve --archive ${REPLAY} --resume --instances-dir ${DIR} --generations 2 --quiet)
expect_ok(${AILS} evolve report ${REPLAY})
if(NOT out MATCHES "\n\\| 2 \\| [1-4] \\|")
  message(FATAL_ERROR "the extended run has no generation 2: ${out}")
endif()
expect_error("can only extend it" ${AILS} evolve --archive ${REPLAY} --resume --instances-dir ${DIR} --generations 1)

# The archive names its instances relative to --instances-dir, so that a copy
# of the instances elsewhere (here: another folder) replays it.
execute_process(COMMAND sqlite3 ${ARCHIVE} "select value from meta where key = 'config'" OUTPUT_VARIABLE stored)
if(NOT stored MATCHES "\"path\": \"X-n101-k25.vrp\"")
  message(FATAL_ERROR "the archive names its instance by a path of this machine: ${stored}")
endif()
file(REMOVE_RECURSE ${WORK}/moved-instances)
file(COPY ${DIR}/X-n101-k25.vrp ${DIR}/bks.csv DESTINATION ${WORK}/moved-instances)

# A replay may evaluate the recorded answers otherwise, and only that.
set(OVERRIDE ${WORK}/cli-replay-override.sqlite)
file(REMOVE ${OVERRIDE} ${OVERRIDE}-wal ${OVERRIDE}-shm)
expect_ok(${AILS} evolve --replay ${ARCHIVE} --archive ${OVERRIDE} --instances-dir ${WORK}/moved-instances --seeds 5
          --iterations 30 --no-early-stop --quiet)
execute_process(COMMAND sqlite3 ${OVERRIDE} "select value from meta where key = 'config'" OUTPUT_VARIABLE stored)
foreach(part "\"seeds\": \\[\n *5\n *\\]" "\"iterations\": 30," "\"early_stop\": false" "\"population_size\": 4")
  if(NOT stored MATCHES "${part}")
    message(FATAL_ERROR "the replay's configuration lacks '${part}': ${stored}")
  endif()
endforeach()
execute_process(COMMAND sqlite3 ${OVERRIDE} "select count(*) from evaluations where seed != 5" OUTPUT_VARIABLE other)
if(NOT other EQUAL 0)
  message(FATAL_ERROR "the replay ran seeds it was not given")
endif()
file(REMOVE ${OVERRIDE} ${OVERRIDE}-wal ${OVERRIDE}-shm)
expect_error("keeps the recorded run's --population" ${AILS} evolve --replay ${ARCHIVE} --archive ${OVERRIDE} --population 6)

# Answers per operator, from a committed offline run (a copy: the report must not touch the original):
# O2's generator made 221 programs for 200 candidates, 21 of them after a rejected one.
file(COPY_FILE ${SRC}/docs/evolve-train10/train.sqlite ${WORK}/train-copy.sqlite)
expect_ok(${AILS} evolve report ${WORK}/train-copy.sqlite)
foreach(part "## Answers per operator" "\\| O1 \\| 207 \\| 207 \\(100 %\\) \\| 0 \\| 0 \\| 0 \\|"
             "\\| O2 \\| 200 \\| 179 \\(90 %\\) \\| 21 \\| 0 \\| 21 \\|")
  if(NOT out MATCHES "${part}")
    message(FATAL_ERROR "report lacks '${part}': ${out}")
  endif()
endforeach()
