add_executable(ails
  BenchCommand.cpp
  BenchReport.cpp
  BestKnown.cpp
  CheckSolutionCommand.cpp
  ProgressLine.cpp
  Protocols.cpp
  SearchOptions.cpp
  SolveCommand.cpp
  Svg.cpp
  main.cpp
)
target_link_libraries(ails PRIVATE ails_solver CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
