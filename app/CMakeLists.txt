# The command lines: `ails` (solve, check-solution, bench, evolve) and `ails-dsl`.
add_executable(ails
  BenchCommand.cpp
  BenchReport.cpp
  BestKnown.cpp
  CheckSolutionCommand.cpp
  EvolveCommand.cpp
  EvolveReport.cpp
  InstancePaths.cpp
  ProgressLine.cpp
  Protocols.cpp
  SearchOptions.cpp
  SolveCommand.cpp
  Svg.cpp
  main.cpp
)
target_link_libraries(ails PRIVATE ails_evolve ails_loader ails_solver CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
if(AILS_WITH_MPI)
  target_link_libraries(ails PRIVATE ails_evolve_mpi)
endif()

add_executable(ails-dsl DslMain.cpp)
target_link_libraries(ails-dsl PRIVATE ails_loader CLI11::CLI11 nlohmann_json::nlohmann_json)
