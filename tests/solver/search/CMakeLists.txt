add_executable(solver_search_tests
  FeasibilityPhaseTest.cpp
  LocalSearchTest.cpp
  MoveCheck.cpp
  OrOptTest.cpp
  RelocateTest.cpp
  SwapStarTest.cpp
  SwapTest.cpp
  TwoOptStarTest.cpp
  TwoOptTest.cpp
)
target_link_libraries(solver_search_tests PRIVATE ails_solver_test_support GTest::gtest_main)
gtest_discover_tests(solver_search_tests DISCOVERY_TIMEOUT 60)
