# The one exit-code table (README "Exit codes") on every command a user runs:
# 0 success, --help and --version; 1 a check failed; 2 bad input or usage; never CLI11's own codes.
function(expect_exit want pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL ${want} OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${ARGN}: expected exit ${want} and '${pattern}', got ${rc}: ${out} ${err}")
  endif()
endfunction()

set(X101 ${SRC}/instances/X-n101-k25.vrp)
set(EN ${SRC}/heuristics/en.rh)
set(BAD_RH ${SRC}/tests/dsl/golden/e_unknown_name.rh)
set(ARCHIVE ${SRC}/docs/evolve-train10/train.sqlite)  # report and export open it read-only
set(MISSING ${WORK}/exit-codes-missing)
file(WRITE ${WORK}/exit-codes-invalid.sol "Route #1: 1 2 3\nCost 5\n")
file(WRITE ${WORK}/exit-codes-malformed.sol "Route #1: 1 2 3\nCost five\n")

# --version: the name, the project version, the JIT and MPI as built.
foreach(program ${AILS} ${DSL} ${LLM_SERVER} ${SIMULATION})
  get_filename_component(name ${program} NAME)
  expect_exit(0 "^${name} ${VERSION}[^\n]*\nJIT: [^\n]+\nMPI: (on|off)\n$" ${program} --version)
  expect_exit(0 "Usage" ${program} --help)
  expect_exit(2 "error: " ${program} --bogus)
endforeach()

# ails solve
expect_exit(0 "Cost [0-9]+" ${AILS} solve ${X101} --iterations 5 -q)
expect_exit(0 "--iterations" ${AILS} solve --help)
expect_exit(2 "error: instance: File does not exist" ${AILS} solve ${MISSING}.vrp)
expect_exit(2 "error: The following argument was not expected: --bogus" ${AILS} solve ${X101} --bogus)
expect_exit(2 "error: --time: 'abc' is not a number" ${AILS} solve ${X101} --time abc)
expect_exit(2 "error: instance is required" ${AILS} solve)
expect_exit(2 "error: A subcommand is required" ${AILS})
expect_exit(2 "error: A subcommand is required" ${AILS} nosuchcommand)
expect_exit(2 "e_unknown_name.rh:4:14: error\\[E301\\]" ${AILS} solve ${X101} --iterations 5 --ruin ${BAD_RH})

# ails check-solution
expect_exit(0 "valid, 2 routes, cost 40" ${AILS} check-solution ${SRC}/tests/solver/data/vrplib-style.vrp
            ${SRC}/tests/solver/data/vrplib-cost-colon.sol)
# The bundled best-known .sol as the vrplib package writes it: "Cost: N", then other keys.
file(READ ${SRC}/instances/X-n101-k25.sol bks)
string(REPLACE "Cost " "Cost: " bks "${bks}")
file(WRITE ${WORK}/exit-codes-vrplib.sol "${bks}Time: 3.2\nVehicles: 26\n")
expect_exit(0 "valid, 26 routes, cost 27591\n$" ${AILS} check-solution ${X101} ${WORK}/exit-codes-vrplib.sol)
expect_exit(0 "ignored the lines with the keys Time, Vehicles" ${AILS} check-solution ${X101}
            ${WORK}/exit-codes-vrplib.sol --verbose)
expect_exit(1 "INVALID" ${AILS} check-solution ${X101} ${WORK}/exit-codes-invalid.sol)
expect_exit(2 "exit-codes-malformed.sol:2: expected a number after 'Cost'" ${AILS} check-solution ${X101}
            ${WORK}/exit-codes-malformed.sol)
expect_exit(2 "error: solution: File does not exist" ${AILS} check-solution ${X101} ${MISSING}.sol)
expect_exit(2 "error: The following argument was not expected: --bogus" ${AILS} check-solution ${X101}
            ${WORK}/exit-codes-invalid.sol --bogus)
expect_exit(2 "error: solution is required" ${AILS} check-solution ${X101})

# ails bench (its success and checks: cli_bench)
expect_exit(0 "Q11" ${AILS} bench --list)
expect_exit(2 "error: --protocol" ${AILS} bench --protocol NOSUCH)
expect_exit(2 "error: --iterations: '0' is not above 0" ${AILS} bench --iterations 0)
expect_exit(2 "error: The following argument was not expected: --bogus" ${AILS} bench --bogus)
expect_exit(2 "error: " ${AILS} bench --instance X-n101-k25 --instances-dir ${MISSING} --iterations 5)

# ails evolve and evolve report (their success: cli_evolve)
expect_exit(0 "--generations" ${AILS} evolve --help)
expect_exit(2 "error: The following argument was not expected: --bogus" ${AILS} evolve --bogus)
expect_exit(2 "error: ${MISSING}.toml was not readable" ${AILS} evolve --config ${MISSING}.toml)
expect_exit(0 "generation" ${AILS} evolve report ${ARCHIVE})
expect_exit(2 "error: archive is required" ${AILS} evolve report)
expect_exit(2 "error: ${MISSING}.sqlite: no archive there" ${AILS} evolve report ${MISSING}.sqlite)
expect_exit(2 "error: The following argument was not expected: --bogus" ${AILS} evolve report ${ARCHIVE} --bogus)

# ails-dsl
expect_exit(0 "en.rh: ok" ${DSL} check ${EN})
expect_exit(1 "error\\[E301\\]" ${DSL} check ${BAD_RH})
expect_exit(2 "error: ${MISSING}.rh: no such file" ${DSL} check ${MISSING}.rh)
expect_exit(2 "error: files is required" ${DSL} check)
expect_exit(0 "selection \\(30 of omega 30\\)" ${DSL} run ${EN} --instance ${X101})
expect_exit(2 "error\\[E301\\]" ${DSL} run ${BAD_RH} --instance ${X101})
expect_exit(2 "error: --omega: Value 0 not in range" ${DSL} run ${EN} --instance ${X101} --omega 0)
expect_exit(2 "error: --instance is required" ${DSL} run ${EN})
expect_exit(0 "ruin expanding_neighbourhood" ${DSL} fmt ${EN})
expect_exit(2 "error: ${MISSING}.rh: no such file" ${DSL} fmt ${MISSING}.rh)
expect_exit(0 "# " ${DSL} reference)
expect_exit(2 "error: A subcommand is required" ${DSL})

# file_llm_server and evolve_scaling_simulation
expect_exit(2 "error: --dir is required" ${LLM_SERVER})
expect_exit(2 "error: --port: Value 70000 not in range" ${LLM_SERVER} --dir ${WORK} --port 70000)
expect_exit(2 "error: archive: File does not exist" ${SIMULATION} ${MISSING}.sqlite)
expect_exit(2 "error: --time-scale: Value -1 not in range" ${SIMULATION} ${ARCHIVE} --time-scale -1)

# The benchmark programs: --version, and a missing instance is an error, not a crash.
string(REPLACE "," ";" BENCHMARKS "${BENCHMARKS}")
foreach(program ${BENCHMARKS})
  get_filename_component(name ${program} NAME)
  expect_exit(0 "^${name} ${VERSION}[^\n]*\nJIT: [^\n]+\nMPI: (on|off)\n$" ${program} --version)
endforeach()
list(GET BENCHMARKS 2 FUEL)
expect_exit(2 "error: ${MISSING}/X/X-n1001-k43.vrp: cannot open file" ${FUEL} --instances-dir ${MISSING})
