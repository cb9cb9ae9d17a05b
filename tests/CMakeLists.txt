find_package(GTest REQUIRED)
include(GoogleTest)

# One folder per source folder; each builds one test executable.
add_subdirectory(solver)
add_subdirectory(dsl)
if(AILS_WITH_JIT)
  add_subdirectory(jit)
endif()
add_subdirectory(evolve)
add_subdirectory(app)

# libFuzzer over parse + check + compile + run, in a clang ASan/UBSan build of its own.
add_test(NAME fuzz.dsl_pipeline
  COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzzer.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 120)
set_tests_properties(fuzz.dsl_pipeline PROPERTIES TIMEOUT 1500)
