# ails-dsl and ails solve --ruin FILE.rh from the command line.
function(expect_rc rc want what)
  if(NOT rc EQUAL ${want})
    message(FATAL_ERROR "${what}: exit ${rc}, expected ${want}")
  endif()
endfunction()

file(GLOB shipped ${SRC}/heuristics/*.rh)
execute_process(COMMAND ${DSL} check ${shipped} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_rc(${rc} 0 "check of the shipped heuristics (${err})")

set(bad ${SRC}/tests/dsl/golden/e_unknown_name.rh)
execute_process(COMMAND ${DSL} check ${bad} RESULT_VARIABLE rc ERROR_VARIABLE err)
expect_rc(${rc} 1 "check of a bad file")
if(NOT err MATCHES "e_unknown_name.rh:4:14: error\\[E301\\]: unknown name 'radus'; did you mean 'radius'\\?\n      radius = radus \\+ 1.0\n +\\^~~~~\n")
  message(FATAL_ERROR "diagnostic not as expected:\n${err}")
endif()
execute_process(COMMAND ${DSL} check --format json ${bad} RESULT_VARIABLE rc OUTPUT_VARIABLE out)
expect_rc(${rc} 1 "check --format json")
string(JSON code GET "${out}" 0 code)
string(JSON line GET "${out}" 0 line)
if(NOT code STREQUAL "E301" OR NOT line EQUAL 4)
  message(FATAL_ERROR "json diagnostics: ${out}")
endif()

foreach(backend jit interp)
  execute_process(COMMAND ${DSL} run ${SRC}/heuristics/pfd.rh --instance ${INSTANCE} --omega 12 --seed 5
                          --backend ${backend} --param luck=0.5
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out_${backend})
  expect_rc(${rc} 0 "run on ${backend}")
  string(REGEX MATCH "selection \\(12 of omega 12\\):[ 0-9]+" sel_${backend} "${out_${backend}}")
endforeach()
if(NOT sel_jit OR NOT sel_jit STREQUAL sel_interp)
  message(FATAL_ERROR "jit and interp runs differ or are empty:\n${out_jit}\n${out_interp}")
endif()

execute_process(COMMAND ${DSL} run ${SRC}/tests/dsl/golden/r_fuel_endless_loop.rh --instance ${INSTANCE} --fuel 50
                RESULT_VARIABLE rc OUTPUT_VARIABLE out)
expect_rc(${rc} 1 "run of a faulting heuristic")
if(NOT out MATCHES "status: .*r_fuel_endless_loop.rh:4:5: R1 loop budget exhausted")
  message(FATAL_ERROR "fault not reported: ${out}")
endif()

execute_process(COMMAND ${DSL} fmt ${SRC}/heuristics/en.rh RESULT_VARIABLE rc OUTPUT_VARIABLE canonical)
expect_rc(${rc} 0 "fmt")
file(WRITE ${WORK}/canonical.rh "${canonical}")
execute_process(COMMAND ${DSL} fmt ${WORK}/canonical.rh OUTPUT_VARIABLE again)
if(NOT canonical STREQUAL again OR canonical MATCHES "#")
  message(FATAL_ERROR "fmt is not canonical:\n${canonical}\n---\n${again}")
endif()

if(HAVE_JIT)
  execute_process(COMMAND ${DSL} ir ${SRC}/heuristics/en.rh RESULT_VARIABLE rc OUTPUT_VARIABLE ir)
  expect_rc(${rc} 0 "ir")
  if(NOT ir MATCHES "define void @ails_rh_expanding_neighbourhood")
    message(FATAL_ERROR "ir: ${ir}")
  endif()
endif()

execute_process(COMMAND ${AILS} solve ${INSTANCE} --ruin ${SRC}/heuristics/en.rh:step=10 --ruin concentric
                        --iterations 200 --json -q
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
expect_rc(${rc} 0 "solve with a .rh heuristic (${err})")
string(JSON name GET "${out}" ruins 0 name)
string(JSON faulted GET "${out}" ruins 0 faulted_calls)
if(NOT name STREQUAL "expanding_neighbourhood:step=10" OR NOT faulted EQUAL 0)
  message(FATAL_ERROR "solve json: ${out}")
endif()

execute_process(COMMAND ${AILS} solve ${INSTANCE} --ruin ${bad} --iterations 10 RESULT_VARIABLE rc ERROR_VARIABLE err)
expect_rc(${rc} 2 "solve with a bad .rh")
if(NOT err MATCHES "e_unknown_name.rh:4:14: error\\[E301\\]")
  message(FATAL_ERROR "solve did not show the diagnostic: ${err}")
endif()
execute_process(COMMAND ${AILS} solve ${INSTANCE} --ruin ${SRC}/heuristics/en.rh:size=3 --iterations 10
                RESULT_VARIABLE rc ERROR_VARIABLE err)
expect_rc(${rc} 2 "solve with an unknown parameter")
if(NOT err MATCHES "has no parameter 'size' \\(it has: step\\)")
  message(FATAL_ERROR "unknown parameter: ${err}")
endif()

# docs/dsl-reference.md is what `ails-dsl reference` prints: the docs cannot drift from the checker.
execute_process(COMMAND ${DSL} reference RESULT_VARIABLE rc OUTPUT_VARIABLE reference)
expect_rc(${rc} 0 "reference")
file(READ ${SRC}/docs/dsl-reference.md committed)
if(NOT reference STREQUAL committed)
  message(FATAL_ERROR "docs/dsl-reference.md is stale: regenerate it with `ails-dsl reference > docs/dsl-reference.md`")
endif()
