#include "app/PairedReport.h"

#include "app/RunCsv.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace app;

// Three arms on two instances with three seeds. Against a, b's differences are
// -0.3, 0, -0.4 (I1) and -0.1, +0.2, -0.5 (I2): 4 wins, 1 tie, 1 loss, mean
// -1.1 / 6; Wilcoxon without the zero: ranks 1..5, W+ = 2, and of the 32 sign
// patterns 3 have W+ <= 2, so p = 6 / 32. c equals a where it ran and timed out once.
std::vector<RunRecord> handMadeRuns() { return readRunCsv(AILS_TEST_DATA_DIR "/paired-runs.csv"); }

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(BenchPairedReport, GivesEachArmsMeanGapPerInstance) {
  const std::string report = pairedReport(handMadeRuns(), {"hand-made", {}, 0});
  EXPECT_TRUE(has(report, "### hand-made")) << report;
  EXPECT_TRUE(has(report, "| instance | budget (s) | a gap % | b gap % | c gap % |")) << report;
  EXPECT_TRUE(has(report, "| I1 | 1 | 0.400 | 0.167 | 0.350 (1 of 3 failed) |")) << report;
  EXPECT_TRUE(has(report, "| I2 | 2 | 1.000 | 0.867 | 1.000 |")) << report;
  EXPECT_TRUE(has(report, "| **mean** | | **0.700** | **0.517** | **0.675** |")) << report;
}

TEST(BenchPairedReport, ComparesEveryArmWithTheFirstPairByPair) {
  const std::string report = pairedReport(handMadeRuns(), {"hand-made", {}, 0});
  EXPECT_TRUE(has(report, "| b | 6 | -0.183 | [")) << report;
  EXPECT_TRUE(has(report, "| 4 / 1 / 1 | 0.188 (exact) |")) << report;
  EXPECT_TRUE(has(report, "| c | 5 of 6 | +0.000 | [+0.000, +0.000] | 0 / 5 / 0 | 1 (all ties) |")) << report;
}

TEST(BenchPairedReport, ShowsSpeedFailuresAndUncheckedCosts) {
  const std::string report = pairedReport(handMadeRuns(), {"hand-made", {}, 0});
  EXPECT_TRUE(has(report, "| a | 6 | 6 | 0 | n/a | 2.00 |")) << report;
  EXPECT_TRUE(has(report, "| b | 6 | 6 | 6 | 1000 | 1.60 |")) << report;
  EXPECT_TRUE(has(report, "- a: 6 solution(s) not re-checked by the checker.")) << report;
  EXPECT_TRUE(has(report, "- a: cost as printed.")) << report;
  EXPECT_TRUE(has(report, "- **timeout**: c on I1 seed 1: timed out after 31.5 s")) << report;
  EXPECT_TRUE(has(report, "17 of 18 runs gave a solution; 1 FAILED.")) << report;
}

TEST(BenchPairedReport, TheToleranceMakesTies) {
  const std::string report = pairedReport(handMadeRuns(), {"hand-made", {"a", "b"}, 0.25});
  EXPECT_TRUE(has(report, "| 3 / 3 / 0 |")) << report;  // |-0.1|, |+0.2| and 0 are ties
  EXPECT_FALSE(has(report, "c gap %")) << report;
}

TEST(BenchPairedReport, NamesTheBudgetsUnit) {
  std::vector<RunRecord> runs = handMadeRuns();
  for (RunRecord& r : runs) r.budgetUnit = BudgetUnit::Iterations, r.budget *= 1000;
  const std::string report = pairedReport(runs, {"iterations", {}, 0});
  EXPECT_TRUE(has(report, "| instance | budget (iterations) | a gap % |")) << report;
  EXPECT_TRUE(has(report, "| I2 | 2000 | 1.000 |")) << report;
  // Runs under budgets of both units (from two CSVs, say): each cell says its own.
  runs.front().budgetUnit = BudgetUnit::Seconds, runs.front().budget = 1;
  const std::string mixed = pairedReport(runs, {"mixed", {}, 0});
  EXPECT_TRUE(has(mixed, "| instance | budget | a gap % |")) << mixed;
  EXPECT_TRUE(has(mixed, "| I2 | 2000 iterations | 1.000 |")) << mixed;
}

}  // namespace
}  // namespace ails::test
