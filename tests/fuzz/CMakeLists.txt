# The libFuzzer targets (-DAILS_FUZZ=ON, clang only; run-fuzzer.sh builds and runs them) and,
# in the test build, the tests of what they share: the dictionary and the generator's byte input.
if(AILS_FUZZ)
  add_executable(dsl_fuzz_seeds SeedPrograms.cpp ${PROJECT_SOURCE_DIR}/tests/dsl/ProgramGenerator.cpp)
  target_include_directories(dsl_fuzz_seeds PRIVATE ${PROJECT_SOURCE_DIR})
  # Not a fuzz target: without coverage hooks it links without libFuzzer.
  target_compile_options(dsl_fuzz_seeds PRIVATE -fno-sanitize=fuzzer-no-link)

  add_executable(dsl_frontend_fuzzer FrontendFuzzer.cpp Finding.cpp)
  target_link_libraries(dsl_frontend_fuzzer PRIVATE ails_dsl)
  target_link_options(dsl_frontend_fuzzer PRIVATE -fsanitize=fuzzer)

  # The interpreter against the JIT: only where there is one.
  if(AILS_WITH_JIT)
    add_executable(dsl_differential_fuzzer DifferentialFuzzer.cpp Finding.cpp ByteChoices.cpp
      ${PROJECT_SOURCE_DIR}/tests/dsl/DslTestSupport.cpp ${PROJECT_SOURCE_DIR}/tests/dsl/ProgramGenerator.cpp)
    target_link_libraries(dsl_differential_fuzzer PRIVATE ails_loader)
    target_link_options(dsl_differential_fuzzer PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(dsl_differential_fuzzer PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances")
  endif()
endif()

if(AILS_BUILD_TESTS)
  add_executable(fuzz_tests ByteChoicesTest.cpp ByteChoices.cpp DictionaryTest.cpp)
  target_link_libraries(fuzz_tests PRIVATE ails_dsl_test_support GTest::gtest GTest::gtest_main)
  gtest_discover_tests(fuzz_tests DISCOVERY_TIMEOUT 60)
endif()
