# `--config run.toml`: a key or section that names no option or command is an
# error (exit 2) with the file:line:col, the key, and the nearest valid name.
function(expect_config_error toml pattern)
  file(WRITE ${WORK}/config-error.toml "${toml}")
  # An unknown protocol ends at once a run that the configuration did not stop.
  execute_process(COMMAND ${AILS} evolve --config ${WORK}/config-error.toml --archive ${WORK}/config-error.sqlite
                          --protocol NO-SUCH-PROTOCOL
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 2 OR NOT err MATCHES "${pattern}")
    message(FATAL_ERROR "${toml}: expected exit 2 and '${pattern}', got ${rc}: ${out} ${err}")
  endif()
  if(EXISTS ${WORK}/config-error.sqlite)
    message(FATAL_ERROR "a refused configuration started a run")
  endif()
endfunction()

file(REMOVE ${WORK}/config-error.sqlite)
set(E "config-error.toml")
expect_config_error("[evolve]\npopulaton = 3\n"
                    "${E}:2:1: \\[evolve\\] has no key `populaton`; did you mean `population`\\?")
expect_config_error("# a run\n[evolve]\ngenerations = 2\n  llm-grammer = \"vllm\"\n"
                    "${E}:4:3: \\[evolve\\] has no key `llm-grammer`; did you mean `llm-grammar`\\?")
expect_config_error("[evolve]\ninstance = [\"X-n101-k25\"]\n[evolve.validate]\nalpah = 0.1\n"
                    "${E}:4:1: \\[evolve.validate\\] has no key `alpah`; did you mean `alpha`\\?")
# CLI11's TOML reader takes an array on one line only (it read the lines after as keys).
expect_config_error("[evolve]\n  instance = [\n  \"X-n101-k25\",\n]\n"
                    "${E}:2:3: the array of `instance` goes on over several lines; write it on one line")
# A bracket inside a string or a comment opens no array.
expect_config_error("[evolve]\nllm-model = \"a[1\"  # [todo\npopulaton = 3\n"
                    "${E}:3:1: \\[evolve\\] has no key `populaton`; did you mean `population`\\?")
expect_config_error("[evolv]\npopulation = 3\n" "${E}:1:1: no command `evolv` for the section \\[evolv\\]; did you mean \\[evolve\\]\\?")
expect_config_error("[solve]\niteratoins = 5\n" "${E}:2:1: \\[solve\\] has no key `iteratoins`; did you mean `iterations`\\?")
expect_config_error("[evolve]\nzzzzzzzzzzzz = 1\n" "${E}:2:1: \\[evolve\\] has no key `zzzzzzzzzzzz`\n")
