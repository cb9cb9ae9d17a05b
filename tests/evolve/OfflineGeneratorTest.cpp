// The offline generator: every operator yields programs that check, differ
// from their parents, and depend only on the request's seed.

#include "evolve/OfflineGenerator.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

namespace ails::test {
namespace {

using namespace evolve;

void loadShippedHeuristics(std::vector<ParentInfo>& parents) {
  long long id = 1;
  for (const char* name : {"concentric", "sequential", "en", "ddd", "pfd"}) {
    std::ifstream in(std::string(AILS_SOURCE_DIR) + "/heuristics/" + name + ".rh");
    std::stringstream text;
    text << in.rdbuf();
    auto program = compileText(text.str());
    ASSERT_TRUE(program) << name;
    parents.push_back({id++, program, name, 1.0});
  }
}

class OfflineOperators : public ::testing::TestWithParam<Operator> {};

TEST_P(OfflineOperators, MakeNewProgramsThatCheck) {
  std::vector<ParentInfo> parents;
  ASSERT_NO_FATAL_FAILURE(loadShippedHeuristics(parents));
  OfflineGenerator generator;
  int valid = 0;
  std::set<std::string> distinct;
  const int requests = 40;
  for (int i = 0; i < requests; ++i) {
    GenerationRequest r;
    r.op = GetParam();
    r.seed = 1000 + i;
    r.parents = {parents[i % parents.size()], parents[(i + 1) % parents.size()]};
    const GeneratedCandidate out = generator.generate(r);
    if (out.source.empty()) continue;
    ++valid;
    std::string errors;
    ASSERT_TRUE(compileText(out.source, &errors)) << errors << "\n" << out.source;
    for (const auto& p : r.parents) EXPECT_NE(out.source, p.program->canonical);
    EXPECT_EQ(out.description.substr(0, 2), operatorName(r.op));
    distinct.insert(out.source);
    // The same request gives the same program.
    EXPECT_EQ(generator.generate(r).source, out.source);
  }
  EXPECT_GE(valid, requests * 3 / 4) << operatorName(GetParam());
  EXPECT_GE(distinct.size(), static_cast<std::size_t>(valid) * 3 / 4) << operatorName(GetParam());
}

// A parent whose work is in its helpers: edits land inside them and keep them
// valid (a helper's scope, its returns on every path).
TEST(OfflineGenerator, EditsInsideHelpersKeepThemValid) {
  const auto withHelpers = compileText(
      "fn take(c: customer, weight: float) -> bool {\n"
      "    if dist(depot(), c) * weight > 10.0 {\n"
      "        return false\n"
      "    }\n"
      "    return not is_depot(c) and count() < omega and select(c)\n"
      "}\n"
      "fn grow(centre: customer, length: int) {\n"
      "    let after = next(centre)\n"
      "    let grown = 0\n"
      "    while grown < length and not is_depot(after) {\n"
      "        if take(after, 0.5) {\n"
      "            grown += 1\n"
      "        }\n"
      "        after = next(after)\n"
      "    }\n"
      "}\n"
      "ruin strings(length: int = 4) {\n"
      "    for n in neighbours(random_customer()) {\n"
      "        grow(n, length)\n"
      "    }\n"
      "}\n");
  ASSERT_TRUE(withHelpers);
  std::vector<ParentInfo> parents;
  ASSERT_NO_FATAL_FAILURE(loadShippedHeuristics(parents));
  const ParentInfo helperParent{99, withHelpers, "strings", 1.0};
  const std::string ruinBlock = withHelpers->canonical.substr(withHelpers->canonical.find("ruin strings"));
  OfflineGenerator generator;
  for (const Operator op : {Operator::O2, Operator::O3, Operator::O4}) {
    int valid = 0, helpersEdited = 0;
    for (int i = 0; i < 40; ++i) {
      GenerationRequest r;
      r.op = op;
      r.seed = 7000 + i;
      r.parents = {helperParent, parents[i % parents.size()]};
      const GeneratedCandidate out = generator.generate(r);
      if (out.source.empty()) continue;
      ++valid;
      std::string errors;
      const auto program = compileText(out.source, &errors);
      ASSERT_TRUE(program) << errors << "\n" << out.source;
      if (program->program.helpers.size() == 2 && out.source.find(ruinBlock) != std::string::npos) ++helpersEdited;
    }
    EXPECT_GE(valid, 30) << operatorName(op);
    EXPECT_GE(helpersEdited, op == Operator::O2 ? 1 : 10) << operatorName(op);
  }
}

// The names of the programs O1 makes for `requests` seeds; every one must check
// (a form that never checked would be retried away unseen).
std::set<std::string> o1FormNames(OfflineGenerator generator, int requests) {
  std::set<std::string> names;
  for (int i = 0; i < requests; ++i) {
    GenerationRequest r;
    r.op = Operator::O1;
    r.seed = 5000 + i;
    const GeneratedCandidate out = generator.generate(r);
    if (out.source.empty()) continue;
    std::string errors;
    const auto program = compileText(out.source, &errors);
    EXPECT_TRUE(program) << errors << "\n" << out.source;
    if (program) names.insert(program->program.name);
  }
  return names;
}

TEST(OfflineGenerator, O1MakesEveryFormAndEachChecks) {
  EXPECT_EQ(o1FormNames(OfflineGenerator(), 400),
            (std::set<std::string>{"cluster_growth", "filtered_ring", "global_ranking", "multi_centre", "multi_disks",
                                   "ranked_neighbourhood", "route_removal", "route_strings", "scored_strings",
                                   "shaw_growth", "worst_removal"}));
}

// An archive of version 1 replays with version 1's forms only.
TEST(OfflineGenerator, Version1KeepsItsSixForms) {
  EXPECT_EQ(o1FormNames(OfflineGenerator(1), 200),
            (std::set<std::string>{"filtered_ring", "global_ranking", "multi_centre", "ranked_neighbourhood",
                                   "route_strings", "scored_strings"}));
}

INSTANTIATE_TEST_SUITE_P(All, OfflineOperators,
                         ::testing::Values(Operator::O1, Operator::O2, Operator::O3, Operator::O4),
                         [](const auto& info) { return std::string(operatorName(info.param)); });

}  // namespace
}  // namespace ails::test
