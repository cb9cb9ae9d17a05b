find_package(GTest REQUIRED)
include(GoogleTest)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/TestEnvironment.cmake)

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
# The dictionary and generator input tests; the libFuzzer runs themselves
# (tests/fuzz/run-fuzzer.sh) have a build of their own and are steps of .ci/run, not ctest tests.
add_subdirectory(fuzz)
# The install as a CMake package, and the project inside another one.
add_subdirectory(package)
