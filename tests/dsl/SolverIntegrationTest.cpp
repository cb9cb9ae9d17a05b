// .rh heuristics inside AILS: the .rh seeds reproduce a run with the C++
// built-ins exactly; a faulting heuristic is counted and the run goes on.

#include "solver/Ails.h"
#include "solver/BuiltinRuins.h"
#include "solver/SolutionChecker.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace dsl;

solver::SearchResult search(const solver::Instance& instance, std::vector<solver::RuinHeuristic*> ruins) {
  const solver::AilsParams params;
  solver::NeighbourLists neighbours(instance, std::max(params.knnSize, params.varphi));
  solver::Ails ails(instance, neighbours, params, ruins, 7);
  solver::StopRule stop;
  stop.iterations = 400;
  return ails.run(stop, nullptr);
}

std::unique_ptr<DslRuin> load(const std::string& file, loader::Backend backend) {
  return loader::loadDslRuin(std::string(AILS_SOURCE_DIR) + "/heuristics/" + file, backend, kDefaultFuel);
}

TEST(SolverIntegrationTest, RhSeedsReproduceTheBuiltInRunExactly) {
  const solver::Instance instance = readInstance("X-n101-k25.vrp");
  solver::ConcentricRuin concentric;
  solver::SequentialRuin sequential;
  const solver::SearchResult builtin = search(instance, {&concentric, &sequential});
  for (const auto backend : {loader::Backend::Interpreter, loader::Backend::Jit}) {
    if (backend == loader::Backend::Jit && !loader::jitAvailable()) continue;
    auto c = load("concentric.rh", backend);
    auto s = load("sequential.rh", backend);
    const solver::SearchResult dsl = search(instance, {c.get(), s.get()});
    EXPECT_EQ(dsl.cost, builtin.cost);
    EXPECT_EQ(dsl.best.routes, builtin.best.routes);
    EXPECT_EQ(dsl.iterationOfBest, builtin.iterationOfBest);
    EXPECT_EQ(dsl.ruins[0].uses, builtin.ruins[0].uses);
  }
}

TEST(SolverIntegrationTest, PaperHeuristicsRunInsideAilsWithoutFaults) {
  const solver::Instance instance = readInstance("X-n148-k46.vrp");
  for (const char* file : {"en.rh", "ddd.rh", "pfd.rh"}) {
    auto ruin = load(file, loader::jitAvailable() ? loader::Backend::Jit : loader::Backend::Interpreter);
    const solver::SearchResult r = search(instance, {ruin.get()});
    EXPECT_TRUE(solver::checkSolution(instance, r.best, r.cost).feasible) << file;
    EXPECT_EQ(r.ruins[0].faults.faultedCalls, 0) << file;
    EXPECT_EQ(r.ruins[0].faults.underfilled, 0) << file;
    EXPECT_EQ(r.ruins[0].faults.invalidIds, 0) << file;
  }
}

TEST(SolverIntegrationTest, FaultingHeuristicIsCountedAndCompleted) {
  const solver::Instance instance = readInstance("X-n101-k25.vrp");
  const auto program =
      compileText("ruin flaky() {\n  select(random_customer())\n  while true { }\n}\n", nullptr, "flaky.rh");
  DslRuin ruin(program, loader::makeExecutable(program, loader::Backend::Interpreter), {}, 1000, "flaky");
  const solver::SearchResult r = search(instance, {&ruin});
  EXPECT_TRUE(solver::checkSolution(instance, r.best, r.cost).feasible);
  EXPECT_EQ(r.ruins[0].faults.faultedCalls, r.ruins[0].uses);
  EXPECT_EQ(r.ruins[0].faults.underfilled, r.ruins[0].uses);
  EXPECT_EQ(r.ruins[0].lastFault, "flaky.rh:3:3: R1 " + std::string(statusMessage(RuntimeStatus::FuelExhausted)));
}

}  // namespace
}  // namespace ails::test
