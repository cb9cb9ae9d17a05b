find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per source folder; each builds one test executable.
add_subdirectory(stats)
add_subdirectory(solver)
add_subdirectory(dsl)
add_subdirectory(loader)
if(AILS_WITH_JIT)
  add_subdirectory(jit)
endif()
add_subdirectory(evolve)
add_subdirectory(app)

# The libFuzzer run (tests/fuzz/run-fuzzer.sh) has a build of its own and is a step of
# .ci/run, not a ctest test.
