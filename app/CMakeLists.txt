# Loading heuristics (built-in names or .rh files) for both command lines.
add_library(ails_loader STATIC HeuristicLoader.cpp)
target_include_directories(ails_loader PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ails_loader PUBLIC ails_dsl)
if(AILS_WITH_JIT)
  target_link_libraries(ails_loader PUBLIC ails_jit)
  target_compile_definitions(ails_loader PUBLIC AILS_HAVE_JIT)
endif()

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
