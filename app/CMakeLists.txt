# What `--version` prints (app/Version.h.in), fixed when CMake configures: no network, no git needed.
execute_process(COMMAND git describe --always --dirty --tags WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE AILS_GIT_DESCRIBE OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(AILS_WITH_JIT)
  set(AILS_VERSION_JIT "LLVM ${LLVM_PACKAGE_VERSION}")
else()
  set(AILS_VERSION_JIT "off (heuristics run in the interpreter)")
endif()
if(AILS_WITH_MPI)
  set(AILS_VERSION_MPI "on")
else()
  set(AILS_VERSION_MPI "off")
endif()
configure_file(Version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/app/Version.h @ONLY)
# app/Version.h and app/ErrorReporting.h, for every program with --version (the latter needs CLI11 and JSON).
add_library(ails_version INTERFACE)
target_include_directories(ails_version INTERFACE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(ails_version INTERFACE CLI11::CLI11 nlohmann_json::nlohmann_json)

# The side-by-side harness of `ails bench --arm` with the protocol and instance lookup it
# shares with the commands, and the resume command `ails evolve` prints: a library, so that
# the tests can link it.
add_library(ails_bench_harness STATIC
  Ails2Output.cpp
  ArmBench.cpp
  ArmRun.cpp
  ArmSpec.cpp
  BenchPlan.cpp
  BestKnown.cpp
  ChildProcess.cpp
  EvolveResume.cpp
  InstancePaths.cpp
  PairedReport.cpp
  Protocols.cpp
  RunCsv.cpp
  RunBudget.cpp
  RunRecord.cpp
  Scheduling.cpp
  SolutionJson.cpp
)
target_link_libraries(ails_bench_harness PUBLIC ails_solver ails_stats PRIVATE nlohmann_json::nlohmann_json)

# The pictures (route map, convergence curves, evolution plot): a library, so that the tests can link it.
add_library(ails_pictures STATIC CurvesSvg.cpp EvolutionSvg.cpp SvgPlot.cpp Svg.cpp)
target_link_libraries(ails_pictures PUBLIC ails_evolve ails_solver)
# The HTML evolution report (`ails evolve report --html`) and its parts.
add_library(ails_html_report STATIC
  EvolveHtmlReport.cpp
  LineDiff.cpp
  LineageSvg.cpp
  MarkdownHtml.cpp
)
target_link_libraries(ails_html_report PUBLIC ails_evolve)

# The command lines: `ails` (solve, check-solution, bench, evolve) and `ails-dsl`.
add_executable(ails
  ArchivedInstances.cpp
  BenchCommand.cpp
  EarlyStopReport.cpp
  EvolveFidelity.cpp
  EvolveValidation.cpp
  BenchReport.cpp
  CheckSolutionCommand.cpp
  ConfigFile.cpp
  EvolveCommand.cpp
  EvolveReport.cpp
  OptionChecks.cpp
  ProgressLine.cpp
  SearchOptions.cpp
  SolveCommand.cpp
  main.cpp
)
target_link_libraries(ails PRIVATE ails_bench_harness ails_html_report ails_evolve ails_pictures ails_loader ails_solver ails_version CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
if(AILS_WITH_MPI)
  target_link_libraries(ails PRIVATE ails_evolve_mpi)
endif()

add_executable(ails-dsl DslMain.cpp OptionChecks.cpp)
target_link_libraries(ails-dsl PRIVATE ails_loader ails_version CLI11::CLI11 nlohmann_json::nlohmann_json)

if(AILS_INSTALL)
  install(TARGETS ails ails-dsl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
