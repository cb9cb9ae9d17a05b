add_executable(loader_tests
  BackendTest.cpp
  HeuristicLoaderTest.cpp
  ParameterBindingTest.cpp
  ProgramLoaderTest.cpp
  RuinSpecTest.cpp
)
target_link_libraries(loader_tests PRIVATE ails_loader GTest::gtest GTest::gtest_main)
target_compile_definitions(loader_tests PRIVATE AILS_INSTANCES_DIR="${PROJECT_SOURCE_DIR}/instances"
                                                AILS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(loader_tests DISCOVERY_TIMEOUT 60)
