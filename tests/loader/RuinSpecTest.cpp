#include "loader/RuinSpec.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

TEST(RuinSpecTest, TellsRhFilesFromBuiltInNames) {
  EXPECT_TRUE(loader::isDslRuin("en.rh"));
  EXPECT_TRUE(loader::isDslRuin("dir/en.rh:step=3"));
  EXPECT_FALSE(loader::isDslRuin("concentric"));
  EXPECT_FALSE(loader::isDslRuin(".rh"));
  EXPECT_FALSE(loader::isDslRuin("en.rhx"));
}

TEST(RuinSpecTest, SplitsThePathFromItsSettings) {
  const loader::RuinSpec plain = loader::parseRuinSpec("heuristics/en.rh");
  EXPECT_EQ(plain.path, "heuristics/en.rh");
  EXPECT_TRUE(plain.assignments.empty());

  const loader::RuinSpec set = loader::parseRuinSpec("heuristics/en.rh:step=10,,other=1");
  EXPECT_EQ(set.path, "heuristics/en.rh");
  EXPECT_EQ(set.assignments, (std::vector<std::string>{"step=10", "other=1"}));
}

}  // namespace
}  // namespace ails::test
