#include "loader/HeuristicLoader.h"

#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "solver/StartingState.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

std::string heuristic(const std::string& name) { return std::string(AILS_SOURCE_DIR) + "/heuristics/" + name; }

TEST(HeuristicLoaderTest, ARuinValueBecomesALabelledHeuristicWithItsSettings) {
  const solver::StartingState state(solver::readCvrplib(std::string(AILS_INSTANCES_DIR) + "/X-n101-k25.vrp"), 1);
  auto wide = loader::loadDslRuin(heuristic("en.rh") + ":step=30", loader::defaultBackend(), dsl::kDefaultFuel);
  auto narrow = loader::loadDslRuin(heuristic("en.rh"), loader::defaultBackend(), dsl::kDefaultFuel);
  EXPECT_EQ(wide->name(), "expanding_neighbourhood:step=30");
  EXPECT_EQ(narrow->name(), "expanding_neighbourhood");
  solver::SelectionBuffer a, b;
  solver::Random ra(5), rb(5);
  EXPECT_EQ(wide->select(state.view(), 20, ra, a), 0);
  EXPECT_EQ(narrow->select(state.view(), 20, rb, b), 0);
  EXPECT_EQ(a.size(), 20u);
  EXPECT_EQ(b.size(), 20u);
  EXPECT_NE(a.toVector(), b.toVector()) << "step=30 should widen the neighbourhood the same random start grows";
}

TEST(HeuristicLoaderTest, BothBackEndsSelectAlike) {
  if (!loader::jitAvailable()) GTEST_SKIP() << "built without the JIT";
  const solver::StartingState state(solver::readCvrplib(std::string(AILS_INSTANCES_DIR) + "/X-n148-k46.vrp"), 2);
  auto jit = loader::loadDslRuin(heuristic("concentric.rh"), loader::Backend::Jit, dsl::kDefaultFuel);
  auto interp = loader::loadDslRuin(heuristic("concentric.rh"), loader::Backend::Interpreter, dsl::kDefaultFuel);
  solver::SelectionBuffer a, b;
  solver::Random ra(9), rb(9);
  jit->select(state.view(), 15, ra, a);
  interp->select(state.view(), 15, rb, b);
  EXPECT_EQ(a.toVector(), b.toVector());
}

TEST(HeuristicLoaderTest, AnUnknownSettingIsAnInputError) {
  EXPECT_THROW(loader::loadDslRuin(heuristic("en.rh") + ":stepp=3", loader::Backend::Interpreter, 1000),
               solver::InputError);
}

}  // namespace
}  // namespace ails::test
