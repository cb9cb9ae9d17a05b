#include "app/EvolveResume.h"

#include <gtest/gtest.h>

namespace ails::test {
namespace {

TEST(EvolveResume, QuotesOnlyWhatTheShellWouldSplitOrExpand) {
  EXPECT_EQ(app::shellWord("runs/q11-a.sqlite"), "runs/q11-a.sqlite");
  EXPECT_EQ(app::shellWord("my run.sqlite"), "'my run.sqlite'");
  EXPECT_EQ(app::shellWord("it's$HOME"), "'it'\\''s$HOME'");
  EXPECT_EQ(app::shellWord(""), "''");
}

TEST(EvolveResume, WritesDurationsTheOptionReadsBack) {
  EXPECT_EQ(app::durationWord(1800), "30min");
  EXPECT_EQ(app::durationWord(7200), "2h");
  EXPECT_EQ(app::durationWord(90), "90s");
  EXPECT_EQ(app::durationWord(0), "0s");
  EXPECT_EQ(app::durationWord(2.5), "2.5s");
}

TEST(EvolveResume, NamesWhatTheResumedRunNeedsAgain) {
  EXPECT_EQ(app::resumeCommand("evolve.sqlite", "", std::nullopt), "ails evolve --resume --archive evolve.sqlite");
  EXPECT_EQ(app::resumeCommand("a b.sqlite", "../shared/instances", 3600),
            "ails evolve --resume --archive 'a b.sqlite' --instances-dir ../shared/instances --llm-outage-limit 1h");
}

}  // namespace
}  // namespace ails::test
