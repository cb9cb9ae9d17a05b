add_library(ails_solver STATIC
  Ails.cpp
  BuiltinRuins.cpp
  Construction.cpp
  CustomerKdTree.cpp
  CvrplibReader.cpp
  Instance.cpp
  LocalSearch.cpp
  NeighbourLists.cpp
  Recreate.cpp
  RuinHost.cpp
  SolutionChecker.cpp
  SolutionIo.cpp
  StartingState.cpp
  SwapStar.cpp
  WorkingSolution.cpp
)
target_include_directories(ails_solver PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(ails_solver PUBLIC Eigen3::Eigen)
