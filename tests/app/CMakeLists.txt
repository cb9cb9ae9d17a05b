# The command lines end to end, each a CMake script that runs them and checks what they print and write.
set(X101 ${PROJECT_SOURCE_DIR}/instances/X-n101-k25.vrp)
set(WORK ${CMAKE_CURRENT_BINARY_DIR})
if(AILS_WITH_JIT)
  set(HAVE_JIT ON)
else()
  set(HAVE_JIT OFF)
endif()

# Solve, then the independent checker on the written file.
add_test(NAME cli.solve_writes_checked_solution
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DINSTANCE=${X101} -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_solve_and_check.cmake)
add_test(NAME cli.check_solution_rejects_bad_file
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DINSTANCE=${X101} -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_check_rejects.cmake)
add_test(NAME cli.bad_instance_is_a_clear_error
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_instance.cmake)
add_test(NAME cli.bench_runs_and_checks
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDIR=${PROJECT_SOURCE_DIR}/instances -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bench.cmake)
add_test(NAME cli.bench_side_by_side
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDIR=${PROJECT_SOURCE_DIR}/instances -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bench_side_by_side.cmake)
add_test(NAME cli.dsl_tool_and_solve_with_rh
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl> -DINSTANCE=${X101}
          -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK} -DHAVE_JIT=${HAVE_JIT}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_dsl.cmake)
add_test(NAME cli.bad_values_exit_2
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl> -DINSTANCE=${X101}
          -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_values.cmake)
add_test(NAME cli.evolve_llm_outage
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDIR=${PROJECT_SOURCE_DIR}/instances -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve_outage.cmake)
add_test(NAME cli.evolve_config_errors
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve_config.cmake)
add_test(NAME cli.evolve_reads_a_readonly_archive
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve_readonly.cmake)
add_test(NAME cli.evolve_report_export_resume
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl>
          -DDIR=${PROJECT_SOURCE_DIR}/instances -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve.cmake)
add_test(NAME cli.evolve_report_html_in_chromium
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DARCHIVE=${PROJECT_SOURCE_DIR}/docs/evolve-llm/live.sqlite
          -DWORK=${WORK} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_evolve_html.cmake)
set_tests_properties(cli.evolve_report_html_in_chromium PROPERTIES TIMEOUT 400 SKIP_REGULAR_EXPRESSION "SKIPPED: no chromium")
set(BENCHMARKS $<TARGET_FILE:ruin_benchmark> $<TARGET_FILE:setup_benchmark> $<TARGET_FILE:fuel_benchmark>)
if(AILS_WITH_JIT)
  list(APPEND BENCHMARKS $<TARGET_FILE:jit_compile_benchmark> $<TARGET_FILE:limits_benchmark>)
endif()
string(REPLACE ";" "," BENCHMARKS "${BENCHMARKS}")
add_test(NAME cli.exit_codes
  COMMAND ${CMAKE_COMMAND} -DAILS=$<TARGET_FILE:ails> -DDSL=$<TARGET_FILE:ails-dsl> -DBENCHMARKS=${BENCHMARKS}
          -DLLM_SERVER=$<TARGET_FILE:file_llm_server> -DSIMULATION=$<TARGET_FILE:evolve_scaling_simulation>
          -DVERSION=${PROJECT_VERSION} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${WORK}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.cmake)

# The side-by-side harness (app/ArmBench.h and its parts).
add_executable(bench_harness_tests
  Ails2OutputTest.cpp
  ArmSpecTest.cpp
  BenchPlanTest.cpp
  ChildProcessTest.cpp
  EvolveResumeTest.cpp
  PairedReportTest.cpp
  RunCsvTest.cpp
  SchedulingTest.cpp
)
target_link_libraries(bench_harness_tests PRIVATE ails_bench_harness GTest::gtest GTest::gtest_main)
target_compile_definitions(bench_harness_tests PRIVATE AILS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(bench_harness_tests DISCOVERY_TIMEOUT 60)

# The pictures: route map, convergence curves, evolution plot (app/Svg.h, app/EvolveReport.h).
add_executable(picture_tests
  CurvesSvgTest.cpp
  EvolutionSvgTest.cpp
  PictureChecks.cpp
  RouteMapTest.cpp
  SvgPlotTest.cpp
  XmlTree.cpp
)
target_link_libraries(picture_tests PRIVATE ails_pictures ails_solver_test_support GTest::gtest GTest::gtest_main)
target_compile_definitions(picture_tests PRIVATE AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(picture_tests DISCOVERY_TIMEOUT 60)

# The HTML evolution report (app/EvolveHtmlReport.h and its parts).
add_executable(html_report_tests EvolveHtmlReportTest.cpp LineDiffTest.cpp MarkdownHtmlTest.cpp)
target_link_libraries(html_report_tests PRIVATE ails_html_report ails_evolve_test_support GTest::gtest_main)
gtest_discover_tests(html_report_tests DISCOVERY_TIMEOUT 60)

# `--json` of `ails` and `ails-dsl` end to end, parsed (docs/json-schema.md).
add_executable(json_output_tests JsonOutputTest.cpp)
target_link_libraries(json_output_tests PRIVATE ails_solver nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
target_compile_definitions(json_output_tests PRIVATE AILS_BIN="$<TARGET_FILE:ails>" AILS_DSL_BIN="$<TARGET_FILE:ails-dsl>"
                                                     AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(json_output_tests ails ails-dsl)
gtest_discover_tests(json_output_tests DISCOVERY_TIMEOUT 60)
