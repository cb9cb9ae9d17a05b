#include "app/RunCsv.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace ails::test {
namespace {

using namespace app;

RunRecord checkedRun() {
  RunRecord r;
  r.arm = "ours";
  r.instance = "X-n101-k25";
  r.seed = 2;
  r.budget = 2.02;
  r.cost = 27600;
  r.gap = 0.032619;
  r.feasible = r.checked = true;
  r.seconds = 2.115;
  r.iterations = 31234;
  r.searchSeconds = 2.02;
  r.status = RunStatus::Ok;
  return r;
}

void expectSame(const RunRecord& a, const RunRecord& b) {
  EXPECT_EQ(a.arm, b.arm);
  EXPECT_EQ(a.instance, b.instance);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_DOUBLE_EQ(a.budget, b.budget);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.gap, b.gap);
  EXPECT_EQ(a.feasible, b.feasible);
  EXPECT_EQ(a.checked, b.checked);
  EXPECT_DOUBLE_EQ(a.seconds, b.seconds);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.searchSeconds, b.searchSeconds);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.note, b.note);
}

TEST(BenchRunCsv, WritesAndReadsBackEveryField) {
  RunRecord failed;
  failed.arm = "ails2";
  failed.instance = "X-n148-k46";
  failed.budget = 2.96;
  failed.seconds = 34.5;
  failed.status = RunStatus::TimedOut;
  failed.note = "timed out after 34.5 s: \"java\" said, twice\nand more";
  const std::vector<RunRecord> records{checkedRun(), failed};
  const auto path = std::filesystem::temp_directory_path() / "ails-run-csv-test.csv";
  writeRunCsv(path.string(), records);
  const std::vector<RunRecord> back = readRunCsv(path.string());
  std::filesystem::remove(path);
  ASSERT_EQ(back.size(), 2u);
  expectSame(back[0], records[0]);
  expectSame(back[1], records[1]);
}

TEST(BenchRunCsv, WritesTheDocumentedColumns) {
  EXPECT_EQ(runCsvHeader(),
            "arm,instance,seed,budget,budget_unit,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,"
            "note");
  EXPECT_EQ(runCsvLine(checkedRun()), "ours,X-n101-k25,2,2.02,s,27600,0.032619,1,1,2.115,31234,2.020,ok,");
}

TEST(BenchRunCsv, KeepsAnIterationBudget) {
  RunRecord r = checkedRun();
  r.budget = 1000;
  r.budgetUnit = BudgetUnit::Iterations;
  r.iterations = 1000;
  EXPECT_EQ(runCsvLine(r), "ours,X-n101-k25,2,1000,iterations,27600,0.032619,1,1,2.115,1000,2.020,ok,");
  const std::vector<RunRecord> back = parseRunCsv(runCsvText({r}), "iterations.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].budgetUnit, BudgetUnit::Iterations);
  expectSame(back[0], r);
}

TEST(BenchRunCsv, ReadsACsvWrittenBeforeBudgetUnitsAsSeconds) {
  const std::string old =
      "arm,instance,seed,budget,cost,gap,feasible,checked,seconds,iterations,search_seconds,status,note\n"
      "ours,X-n101-k25,2,2.02,27600,0.032619,1,1,2.115,31234,2.020,ok,\n";
  const std::vector<RunRecord> back = parseRunCsv(old, "old.csv");
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].budgetUnit, BudgetUnit::Seconds);
  expectSame(back[0], checkedRun());
  // A line of the new width under the old header is an error, not a shifted record.
  EXPECT_THROW(parseRunCsv(old + runCsvLine(checkedRun()) + "\n", "mixed.csv"), solver::InputError);
}

TEST(BenchRunCsv, NamesTheLineOfABadField) {
  const std::string header = runCsvHeader() + "\n";
  const std::string good = runCsvLine(checkedRun()) + "\n";
  try {
    parseRunCsv(header + good + "ours,X-n101-k25,x,2.02,s,,,0,0,1,,,failed,\n", "runs.csv");
    FAIL() << "a bad seed was accepted";
  } catch (const solver::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("runs.csv:3: seed"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseRunCsv("instance,n,seed\n", "old.csv"), solver::InputError);
  EXPECT_THROW(parseRunCsv(header + "ours,X,1\n", "short.csv"), solver::InputError);
  try {
    parseRunCsv(header + "ours,X-n101-k25,1,2,min,,,0,0,1,,,failed,\n", "unit.csv");
    FAIL() << "an unknown budget unit was accepted";
  } catch (const solver::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("unit.csv:2: budget_unit 'min'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parseRunCsv(header + "ours,X-n101-k25,1,2,s,,,0,0,1,,,crashed,\n", "status.csv"), solver::InputError);
  EXPECT_EQ(parseRunCsv(header + good + "\n", "blank-line.csv").size(), 1u);
}

}  // namespace
}  // namespace ails::test
