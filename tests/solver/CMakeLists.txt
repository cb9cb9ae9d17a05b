# The bundled instances and random solutions, shared by the test folders.
add_library(ails_solver_test_support STATIC TestData.cpp)
target_link_libraries(ails_solver_test_support PUBLIC ails_solver GTest::gtest)
target_compile_definitions(ails_solver_test_support PUBLIC AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances")

add_executable(solver_tests
  AdaptiveControlTest.cpp
  AilsRulesTest.cpp
  AilsTest.cpp
  BuiltinRuinsTest.cpp
  ConstructionTest.cpp
  CvrplibReaderTest.cpp
  FieldFormatsTest.cpp
  NeighbourListsTest.cpp
  RecreateTest.cpp
  RuinHostTest.cpp
  SelectionBufferTest.cpp
  SolutionCheckerTest.cpp
  SolutionIoTest.cpp
  WorkingSolutionTest.cpp
)
target_link_libraries(solver_tests PRIVATE ails_solver_test_support GTest::gtest_main)
target_compile_definitions(solver_tests PRIVATE AILS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(solver_tests DISCOVERY_TIMEOUT 60)

add_subdirectory(search)
