#include "app/ArmSpec.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

using namespace app;

using Words = std::vector<std::string>;

TEST(BenchArmSpec, ReadsAnAils2Arm) {
  const ArmSpec arm = parseArmSpec("ails2=ails2:../shared/anchors/ails2");
  EXPECT_EQ(arm.name, "ails2");
  EXPECT_EQ(arm.kind, ArmSpec::Kind::Ails2);
  EXPECT_EQ(arm.ails2Dir, "../shared/anchors/ails2");
  EXPECT_EQ(arm.spec, "ails2:../shared/anchors/ails2");
}

TEST(BenchArmSpec, ReadsSolveArmsWithAndWithoutArguments) {
  const ArmSpec plain = parseArmSpec("ours=solve");
  EXPECT_EQ(plain.kind, ArmSpec::Kind::Solve);
  EXPECT_TRUE(plain.solveArgs.empty());
  const ArmSpec en = parseArmSpec("en=solve:--ruin heuristics/en.rh:step=10  --gamma 20");
  EXPECT_EQ(en.solveArgs, (Words{"--ruin", "heuristics/en.rh:step=10", "--gamma", "20"}));
}

TEST(BenchArmSpec, ReadsABuildArmWithItsBinary) {
  const ArmSpec old = parseArmSpec("old=build:/tmp/ails-f82ada3");
  EXPECT_EQ(old.kind, ArmSpec::Kind::Solve);
  EXPECT_EQ(old.executable, "/tmp/ails-f82ada3");
  EXPECT_TRUE(old.solveArgs.empty());
  const ArmSpec ruled = parseArmSpec("old=build:../old/ails:--rule swap-star=off --gamma 20");
  EXPECT_EQ(ruled.executable, "../old/ails");
  EXPECT_EQ(ruled.solveArgs, (Words{"--rule", "swap-star=off", "--gamma", "20"}));
  EXPECT_TRUE(parseArmSpec("ours=solve").executable.empty());
}

TEST(BenchArmSpec, SplitsWordsLikeAShell) {
  EXPECT_EQ(splitWords("  a 'b c'  \"d e\"f ''"), (Words{"a", "b c", "d ef", ""}));
  EXPECT_EQ(splitWords(""), Words{});
  EXPECT_THROW(splitWords("--ruin 'my file.rh"), solver::InputError);
}

TEST(BenchArmSpec, RejectsMalformedArms) {
  for (const char* bad : {"solve", "=solve", "a,b=solve", "x=java:dir", "x=ails2", "x=ails2:", "x=build",
                          "x=build:", "x=build::--gamma 20"})
    EXPECT_THROW(parseArmSpec(bad), solver::InputError) << bad;
}

TEST(BenchArmSpec, RejectsFlagsTheHarnessSets) {
  for (const char* bad : {"x=solve:--seed 3", "x=solve:--time=5", "x=solve:--ruin concentric --out a.sol",
                          "x=solve:--iterations 10", "x=solve:--json", "x=build:ails:--seed 3"})
    EXPECT_THROW(parseArmSpec(bad), solver::InputError) << bad;
}

TEST(BenchArmSpec, RejectsTwoArmsOfOneName) {
  EXPECT_EQ(parseArmSpecs({"a=solve", "b=solve:--ruin concentric"}).size(), 2u);
  EXPECT_THROW(parseArmSpecs({"a=solve", "a=solve:--ruin concentric"}), solver::InputError);
}

}  // namespace
}  // namespace ails::test
