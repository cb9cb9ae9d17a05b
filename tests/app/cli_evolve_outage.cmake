# `ails evolve` with an LLM endpoint that never answers (nothing listens on
# port 1) and a 2 s outage limit: one line per pause, then it stops, says how
# to resume, and that command is accepted (and stops the same way).
set(ARCHIVE ${WORK}/outage.sqlite)
file(REMOVE ${ARCHIVE} ${ARCHIVE}-wal ${ARCHIVE}-shm)
file(WRITE ${WORK}/outage.toml "[evolve]\npopulation = 4\ngenerations = 1\noffspring-per-operator = 1\n"
     "iterations = 20\ninstance = [\"X-n101-k25\"]\ninstances-dir = \"${DIR}\"\nquiet = true\nno-validate = true\n"
     "llm-url = \"http://127.0.0.1:1/v1\"\nllm-retries = 0\nllm-outage-limit = \"2s\"\n")

function(expect_outage_stop)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  foreach(part "LLM endpoint unavailable: http://127.0.0.1:1/v1/chat/completions: [^\n]*; next try in 2 s \\(stops after 2 s down\\)\n"
          "error: the LLM request failed: [^\n]*\\(after 2 attempts; the endpoint was down for 2 s, the outage limit\\)"
          "once the endpoint answers, continue it with:\n  ails evolve --resume --archive ${ARCHIVE} --instances-dir ${DIR} --llm-outage-limit 2s\n")
    if(NOT rc EQUAL 2 OR NOT err MATCHES "${part}")
      message(FATAL_ERROR "${ARGN}: expected exit 2 and '${part}', got ${rc}: ${out} ${err}")
    endif()
  endforeach()
  string(REGEX MATCH "  (ails evolve --resume [^\n]*)" resume "${err}")
  set(resume "${CMAKE_MATCH_1}" PARENT_SCOPE)
endfunction()

expect_outage_stop(${AILS} evolve --config ${WORK}/outage.toml --archive ${ARCHIVE})
separate_arguments(resume UNIX_COMMAND "${resume}")
list(POP_FRONT resume)  # "ails": the binary under test instead
expect_outage_stop(${AILS} ${resume})
