// DslRuin, the host of a heuristic inside the solver: what its calls keep
// between them (the selection stamps) does not change what a call selects.

#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <limits>

namespace ails::test {
namespace {

std::vector<int> select(dsl::DslRuin& ruin, const solver::SolutionView& view, int omega, solver::Random& random) {
  solver::SelectionBuffer selected;
  ruin.select(view, omega, random, selected);
  return {selected.data(), selected.data() + selected.size()};
}

// Each call has a new stamp; after 2^32 - 1 calls the stamps restart. Calls
// across the wrap-around select what a fresh host selects from the same stream.
TEST(DslRuinTest, CallsAcrossTheStampsWrapAroundSelectAsAFreshHost) {
  const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1);
  const solver::SolutionView view = state.view();
  std::vector<loader::Backend> backends{loader::Backend::Interpreter};
  if (loader::jitAvailable()) backends.push_back(loader::Backend::Jit);
  for (const auto backend : backends) {
    const std::string file = std::string(AILS_SOURCE_DIR) + "/heuristics/concentric.rh";
    auto fresh = loader::loadDslRuin(file, backend, dsl::kDefaultFuel);
    auto old = loader::loadDslRuin(file, backend, dsl::kDefaultFuel);
    solver::Random freshRandom(5), oldRandom(5);
    // Stamp 1 left on every customer (the first call selects them all), 2 and 3 on a few.
    for (const int omega : {view.numCustomers, 20, 20}) {
      select(*old, view, omega, oldRandom);
      select(*fresh, view, omega, freshRandom);
    }
    old->setStampForTesting(std::numeric_limits<std::uint32_t>::max() - 2);
    for (int call = 0; call < 6; ++call) {
      const auto expected = select(*fresh, view, 20, freshRandom);
      ASSERT_EQ(expected.size(), 20u);
      EXPECT_EQ(select(*old, view, 20, oldRandom), expected) << "call " << call << ", " << loader::backendName(backend);
    }
  }
}

}  // namespace
}  // namespace ails::test
