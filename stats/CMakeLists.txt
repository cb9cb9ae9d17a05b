# Statistics for comparing runs: paired differences, bootstrap intervals, the Wilcoxon signed-rank test, Spearman's rank correlation.
add_library(ails_stats STATIC
  Bootstrap.cpp
  Means.cpp
  PairedComparison.cpp
  Spearman.cpp
  Wilcoxon.cpp
)
target_include_directories(ails_stats PUBLIC ${PROJECT_SOURCE_DIR})
