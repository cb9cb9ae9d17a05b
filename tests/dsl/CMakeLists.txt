# Programs to run and the states to run them on, shared with the JIT and evolve tests.
add_library(ails_dsl_test_support STATIC DslTestSupport.cpp GbnfRecognizer.cpp ProgramGenerator.cpp)
target_link_libraries(ails_dsl_test_support PUBLIC ails_loader ails_solver_test_support)
target_compile_definitions(ails_dsl_test_support PUBLIC AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(dsl_tests
  AstCloneTest.cpp
  BuiltinEquivalenceTest.cpp
  CanonicalFormTest.cpp
  CheckerHintTest.cpp
  DiagnosticsTest.cpp
  DslRuinTest.cpp
  FormatterTest.cpp
  FuelCostTest.cpp
  GoldenTest.cpp
  GrammarTest.cpp
  HostileTest.cpp
  LineEndTest.cpp
  ParamLiteralTest.cpp
  ParserTest.cpp
  ReferenceTest.cpp
  SolutionBuiltinsTest.cpp
  SolverIntegrationTest.cpp
)
target_link_libraries(dsl_tests PRIVATE ails_dsl_test_support GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(dsl_tests DISCOVERY_TIMEOUT 60)
