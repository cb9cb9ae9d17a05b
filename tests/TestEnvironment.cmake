# Read by ctest before it runs any test (TEST_INCLUDE_FILES): no test uses the
# persistent JIT compile cache in the user's home; the cache's own tests set
# AILS_JIT_CACHE to a temporary directory themselves.
set(ENV{AILS_JIT_CACHE} "off")
# `ails evolve` takes its LLM endpoint from OPENAI_BASE_URL when --llm-url is
# not given: the offline runs of the tests must not reach one the user set.
unset(ENV{OPENAI_BASE_URL})
