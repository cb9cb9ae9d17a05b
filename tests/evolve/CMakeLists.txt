# Archives in a temporary folder, `ails` as a child process, an HTTP server on loopback, what judges judge by.
add_library(ails_evolve_test_support STATIC EvolveTestSupport.cpp FileAnswerer.cpp JudgeTestSupport.cpp LoopbackServer.cpp)
target_link_libraries(ails_evolve_test_support PUBLIC ails_evolve ails_solver_test_support
                                               PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(ails_evolve_test_support PUBLIC AILS_BINARY="$<TARGET_FILE:ails>")

add_executable(evolve_tests
  ArchiveTest.cpp
  CandidateJudgeTest.cpp
  CandidateStatusTest.cpp
  ContentHashTest.cpp
  EvolutionTest.cpp
  EvolveLlmCommandTest.cpp
  FileAnswererTest.cpp
  LlmClientTest.cpp
  LlmGeneratorTest.cpp
  LlmServerTest.cpp
  LlmOutageTest.cpp
  OfflineGeneratorTest.cpp
  ProgramCacheTest.cpp
  PromptsTest.cpp
  RaceTest.cpp
  RecordedAnswersTest.cpp
  RunQueueTest.cpp
  StopRuleSimulationTest.cpp
  ValidationTest.cpp
)
target_link_libraries(evolve_tests PRIVATE ails_evolve_test_support ails_dsl_test_support nlohmann_json::nlohmann_json
                                           GTest::gtest_main)
add_dependencies(evolve_tests ails)
gtest_discover_tests(evolve_tests DISCOVERY_TIMEOUT 60)

# An OpenAI-compatible endpoint answered from files: someone outside plays the model (docs/EVOLVE.md).
add_executable(file_llm_server FileLlmServerMain.cpp)
target_link_libraries(file_llm_server PRIVATE ails_evolve_test_support ails_version CLI11::CLI11)

if(AILS_WITH_MPI)
  add_subdirectory(mpi)
endif()
