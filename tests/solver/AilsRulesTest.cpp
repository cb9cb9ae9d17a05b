#include "solver/AilsRules.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace solver;

using Settings = std::vector<std::string>;

TEST(AilsRules, SetsEachRuleByNameAndReportsItBack) {
  AilsParams params;
  EXPECT_EQ(ruleSettings(params), (Settings{"ls-scope=nodes", "schedule-clock=run", "move-choice=first", "repair=ails2",
                                            "repair-weight=graded", "swap-star=nodes", "recreate=ails2", "or-opt=off",
                                            "depot-moves=off", "construction=room", "intra-route=pooled"}));
  const Settings changed{"ls-scope=routes",
                         "schedule-clock=first-iteration",
                         "move-choice=best-per-node",
                         "repair=descent",
                         "repair-weight=lexicographic",
                         "swap-star=off",
                         "recreate=sisr",
                         "or-opt=on",
                         "depot-moves=on",
                         "construction=ails2",
                         "intra-route=after-inter"};
  for (const std::string& setting : changed) setRule(params, setting);
  EXPECT_EQ(params.searchScope, SearchScope::ChangedRoutes);
  EXPECT_EQ(params.scheduleClock, ScheduleClock::FirstIteration);
  EXPECT_EQ(params.moveChoice, MoveChoice::BestPerNode);
  EXPECT_EQ(params.repair, RepairRule::Descent);
  EXPECT_EQ(params.repairWeight, RepairWeight::Lexicographic);
  EXPECT_EQ(params.swapStar, SwapStarRule::Off);
  EXPECT_EQ(params.recreate, RecreateRule::Sisr);
  EXPECT_EQ(params.orOpt, OrOptRule::On);
  EXPECT_EQ(params.depotMoves, DepotMovesRule::On);
  EXPECT_EQ(params.construction, ConstructionRule::Ails2);
  EXPECT_EQ(params.intraRoute, IntraRouteRule::AfterInterRoute);
  EXPECT_EQ(ruleSettings(params), changed);
}

TEST(AilsRules, RefusesUnknownNamesAndValuesNamingTheChoices) {
  AilsParams params;
  auto message = [&](const std::string& assignment) {
    try {
      setRule(params, assignment);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("ls-scope=everything"),
            "--rule ls-scope=everything: unknown value for ls-scope (choices: nodes, routes)");
  EXPECT_EQ(message("scope=nodes"),
            "--rule scope=nodes: unknown rule scope (rules: ls-scope, schedule-clock, move-choice, repair, "
            "repair-weight, swap-star, recreate, or-opt, depot-moves, construction, intra-route)");
  EXPECT_EQ(message("ls-scope"), "--rule ls-scope: expected NAME=VALUE");
  EXPECT_EQ(params.searchScope, SearchScope::ChangedNodes);  // nothing half-set
}

}  // namespace
}  // namespace ails::test
