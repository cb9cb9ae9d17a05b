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
)
target_link_libraries(ails_bench_harness PUBLIC ails_solver ails_stats PRIVATE nlohmann_json::nlohmann_json)

# The command lines: `ails` (solve, check-solution, bench, evolve) and `ails-dsl`.
add_executable(ails
  ArchivedInstances.cpp
  BenchCommand.cpp
  EarlyStopReport.cpp
  EvolveFidelity.cpp
  EvolveValidation.cpp
  BenchReport.cpp
  CheckSolutionCommand.cpp
  EvolveCommand.cpp
  EvolveReport.cpp
  OptionChecks.cpp
  ProgressLine.cpp
  SearchOptions.cpp
  SolveCommand.cpp
  Svg.cpp
  main.cpp
)
target_link_libraries(ails PRIVATE ails_bench_harness ails_evolve ails_loader ails_solver CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
if(AILS_WITH_MPI)
  target_link_libraries(ails PRIVATE ails_evolve_mpi)
endif()

add_executable(ails-dsl DslMain.cpp OptionChecks.cpp)
target_link_libraries(ails-dsl PRIVATE ails_loader CLI11::CLI11 nlohmann_json::nlohmann_json)

if(AILS_INSTALL)
  install(TARGETS ails ails-dsl RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
