add_executable(stats_tests
  BootstrapTest.cpp
  MeansTest.cpp
  PairedComparisonTest.cpp
  SpearmanTest.cpp
  WilcoxonTest.cpp
)
target_link_libraries(stats_tests PRIVATE ails_stats GTest::gtest GTest::gtest_main)
gtest_discover_tests(stats_tests DISCOVERY_TIMEOUT 60)
