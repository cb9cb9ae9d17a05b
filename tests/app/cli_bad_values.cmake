# Bad command-line values on every binary: exit 2 with a message naming the
# option and the value; --help exits 0; a folder named like a --ruin setting.
function(expect_exit want pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${want} OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}: expected exit ${want} and '${pattern}', got ${rc}: ${out} ${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

set(EN ${SRC}/heuristics/en.rh)
set(RUN ${DSL} run ${EN} --instance ${INSTANCE})
set(SOLVE ${AILS} solve ${INSTANCE} --iterations 20 -q)

# Values out of range, negative seeds and counts, CLI11's own errors: all exit 2.
expect_exit(2 "error: --omega: Value 0 not in range 1 to 1000000" ${RUN} --omega 0)
expect_exit(2 "error: --fuel: Value 0 not in range 1 to" ${RUN} --fuel 0)
expect_exit(2 "error: --seed: '-1' is not a whole number of 0 or more" ${RUN} --seed -1)
expect_exit(2 "error: --fuel: Value 0 not in range 1 to" ${SOLVE} --fuel 0)
expect_exit(2 "error: --seed: '-1' is not a whole number of 0 or more" ${SOLVE} --seed -1)
expect_exit(2 "error: --seed: '99999999999999999999' is too large" ${SOLVE} --seed 99999999999999999999)
expect_exit(2 "error: --seed: '0x10' is not a whole number" ${SOLVE} --seed 0x10)
expect_exit(2 "error: --time: 'nan' is not above 0" ${SOLVE} --time nan)
expect_exit(2 "error: --target: 'nan' is not a finite number" ${SOLVE} --target nan)
expect_exit(2 "error: --bks: 'inf' is not a finite number" ${SOLVE} --bks inf)
expect_exit(2 "error: --iterations: '-5' is not above 0" ${SOLVE} --iterations -5)
expect_exit(2 "error: --seeds: '-2' is not a whole number of 0 or more" ${AILS} bench --seeds 1,-2)
expect_exit(2 "error: --fuel: '0' is not above 0" ${AILS} evolve --fuel 0)
expect_exit(2 "error: --seed: '-1' is not a whole number of 0 or more" ${AILS} evolve --seed -1)
expect_exit(2 "error: --seeds: '-1' is not a whole number of 0 or more" ${AILS} evolve --seeds -1)
expect_exit(2 "error: --llm-max-tokens: Value -5 not in range" ${AILS} evolve --llm-max-tokens -5)
expect_exit(2 "error: --seeds: '-3' is not a whole number of 0 or more" ${AILS} evolve validate x.sqlite --seeds -3)
expect_exit(2 "error: --top: Value 0 not in range" ${AILS} evolve export x.sqlite --top 0)
expect_exit(2 "error: --llm-outage-limit: '5x' is not a duration" ${AILS} evolve --llm-outage-limit 5x)
expect_exit(2 "error: --llm-outage-limit: '-1min' is a negative duration" ${AILS} evolve --llm-outage-limit -1min)
expect_exit(2 "error: instance: File does not exist: ${WORK}/missing.vrp" ${AILS} solve ${WORK}/missing.vrp)
expect_exit(2 "error: The following argument was not expected: --no-such-flag" ${SOLVE} --no-such-flag)
expect_exit(2 "`ails solve --help` lists the options" ${SOLVE} --no-such-flag)
expect_exit(2 "error: A subcommand is required" ${AILS})
expect_exit(2 "error: The following argument was not expected: --no-such-flag" ${DSL} check --no-such-flag ${EN})
expect_exit(2 "error: --format: " ${DSL} check --format yaml ${EN})
# A configuration file's values are checked as the command line's.
file(WRITE ${WORK}/bad-seed.toml "[evolve]\nseed = -4\n")
expect_exit(2 "error: --seed: '-4' is not a whole number of 0 or more" ${AILS} evolve --config ${WORK}/bad-seed.toml)

# --help still exits 0, on every command.
expect_exit(0 "Usage" ${AILS} --help)
expect_exit(0 "--llm-outage-limit" ${AILS} evolve --help)
expect_exit(0 "--omega" ${DSL} run --help)

# Integers are decimal: a leading 0 is not octal.
expect_exit(0 "\"seed\":10," ${SOLVE} --seed 010 --json)

# A folder whose name looks like a setting: the path runs to the last .rh: that starts settings.
set(ODD "${WORK}/d.rh:x")
file(REMOVE_RECURSE ${ODD})
file(MAKE_DIRECTORY ${ODD})
file(COPY ${EN} DESTINATION ${ODD})
expect_exit(0 "\"name\":\"expanding_neighbourhood\"" ${SOLVE} --json --ruin ${ODD}/en.rh)
expect_exit(0 "\"name\":\"expanding_neighbourhood:step=10\"" ${SOLVE} --json --ruin ${ODD}/en.rh:step=10)
expect_exit(2 "error: ${ODD}/nothing.rh: no such file" ${SOLVE} --ruin ${ODD}/nothing.rh)
