add_library(ails_solver STATIC
  Ails.cpp
  AilsRules.cpp
  BuiltinRuins.cpp
  Construction.cpp
  CustomerKdTree.cpp
  CvrplibReader.cpp
  Instance.cpp
  NeighbourLists.cpp
  Recreate.cpp
  RuinHost.cpp
  SolutionChecker.cpp
  SolutionIo.cpp
  StartingState.cpp
  WorkingSolution.cpp
  search/FeasibilityPhase.cpp
  search/LocalSearch.cpp
  search/OrOpt.cpp
  search/Relocate.cpp
  search/Swap.cpp
  search/SwapStar.cpp
  search/TwoOpt.cpp
  search/TwoOptStar.cpp
)
ails_public_library(ails_solver solver)
target_link_libraries(ails_solver PUBLIC Eigen3::Eigen)
