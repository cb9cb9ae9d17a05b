add_executable(jit_tests
  CompileTierTest.cpp
  DifferentialTest.cpp
  JitTest.cpp
  ObjectCacheTest.cpp
  ParallelCompileTest.cpp
)
target_link_libraries(jit_tests PRIVATE ails_dsl_test_support GTest::gtest GTest::gtest_main)
gtest_discover_tests(jit_tests DISCOVERY_TIMEOUT 60)
