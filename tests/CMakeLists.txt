find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(solver_tests
  CheckerTest.cpp
  ConstructionTest.cpp
  DeterminismTest.cpp
  EndToEndTest.cpp
  LocalSearchDeltaTest.cpp
  ReaderTest.cpp
  RuinHostTest.cpp
  SolutionIoTest.cpp
  TestData.cpp
)
target_link_libraries(solver_tests PRIVATE ails_solver GTest::gtest GTest::gtest_main)
target_compile_definitions(solver_tests PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances")
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60)

add_executable(dsl_tests
  dsl/AstCloneTest.cpp
  dsl/BuiltinEquivalenceTest.cpp
  dsl/DifferentialTest.cpp
  dsl/DslTestSupport.cpp
  dsl/FormatterTest.cpp
  dsl/GbnfRecognizer.cpp
  dsl/GoldenTest.cpp
  dsl/GrammarTest.cpp
  dsl/HostileTest.cpp
  dsl/ProgramGenerator.cpp
  dsl/SolverIntegrationTest.cpp
)
if(AILS_WITH_JIT)
  target_sources(dsl_tests PRIVATE dsl/JitTest.cpp)
endif()
target_link_libraries(dsl_tests PRIVATE ails_loader GTest::gtest GTest::gtest_main)
target_compile_definitions(dsl_tests PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances"
                                             AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(dsl_tests DISCOVERY_TIMEOUT 60)

# The command line end to end: solve, then the independent checker on the written file.
set(X101 ${PROJECT_SOURCE_DIR}/instances/X-n101-k25.vrp)
add_test(NAME cli.solve_writes_checked_solution
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DINSTANCE=${X101} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_solve_and_check.cmake)
add_test(NAME cli.check_solution_rejects_bad_file
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DINSTANCE=${X101} -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check_rejects.cmake)
add_test(NAME cli.bad_instance_is_a_clear_error
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_instance.cmake)
add_test(NAME cli.bench_runs_and_checks
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDIR=${PROJECT_SOURCE_DIR}/instances -DWORK=${CMAKE_CURRENT_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bench.cmake)

# libFuzzer over parse + check + compile + run, in a clang ASan/UBSan build of its own.
add_test(NAME fuzz.dsl_pipeline
  COMMAND ${PROJECT_SOURCE_DIR}/tests/fuzz/run-fuzzer.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/fuzz 120)
set_tests_properties(fuzz.dsl_pipeline PROPERTIES TIMEOUT 1500)

if(AILS_WITH_JIT)
  set(HAVE_JIT ON)
else()
  set(HAVE_JIT OFF)
endif()
add_test(NAME cli.dsl_tool_and_solve_with_rh
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl> -DINSTANCE=${X101}
          -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR} -DHAVE_JIT=${HAVE_JIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_dsl.cmake)

add_executable(evolve_tests
  dsl/DslTestSupport.cpp
  dsl/GbnfRecognizer.cpp
  evolve/CandidateStatusTest.cpp
  evolve/EvolutionTest.cpp
  evolve/EvolveTestSupport.cpp
  evolve/LlmClientTest.cpp
  evolve/LoopbackServer.cpp
  evolve/OfflineGeneratorTest.cpp
  evolve/PromptsTest.cpp
)
target_link_libraries(evolve_tests PRIVATE ails_evolve nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(evolve_tests PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances"
                                                AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" AILS_BINARY="$<TARGET_FILE:ails>")
add_dependencies(evolve_tests ails)
gtest_discover_tests(evolve_tests DISCOVERY_TIMEOUT 60)
if(AILS_WITH_MPI)
  add_executable(mpi_tests evolve/EvolveTestSupport.cpp evolve/MpiTest.cpp)
  target_link_libraries(mpi_tests PRIVATE ails_evolve_mpi GTest::gtest GTest::gtest_main)
  target_compile_definitions(mpi_tests PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances"
                                               AILS_BINARY="$<TARGET_FILE:ails>" MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_tests ails)
  gtest_discover_tests(mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE)
endif()
add_test(NAME cli.evolve_report_export_resume
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl> -DDIR=${PROJECT_SOURCE_DIR}/instances
          -DWORK=${CMAKE_CURRENT_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve.cmake)
