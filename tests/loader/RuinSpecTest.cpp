#include "loader/RuinSpec.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

namespace ails::test {
namespace {

namespace fs = std::filesystem;

// A fresh folder for this test, removed at the end.
class RuinSpecFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("ails-ruinspec-" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }
  std::string file(const std::string& relative) {
    const fs::path path = folder_ / relative;
    fs::create_directories(path.parent_path());
    std::ofstream(path) << "ruin h() {}\n";
    return path.string();
  }
  fs::path folder_;
};

TEST(RuinSpecTest, TellsRhFilesFromBuiltInNames) {
  EXPECT_TRUE(loader::isDslRuin("en.rh"));
  EXPECT_TRUE(loader::isDslRuin("dir/en.rh:step=3"));
  EXPECT_TRUE(loader::isDslRuin("d.rh:x/en.rh"));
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

  const loader::RuinSpec none = loader::parseRuinSpec("en.rh:");
  EXPECT_EQ(none.path, "en.rh");
  EXPECT_TRUE(none.assignments.empty());
}

TEST(RuinSpecTest, HandsAnyValueToTheParameterBindingToJudge) {
  // What a value means is ParameterBinding's to say; the split only needs name=value.
  EXPECT_EQ(loader::parseRuinSpec("en.rh:step=abc,x=-1e3").assignments,
            (std::vector<std::string>{"step=abc", "x=-1e3"}));
}

TEST(RuinSpecTest, TakesTheWholeValueAsThePathWhenNoSettingsFollow) {
  // Not files here: what follows ".rh:" is the rest of a path, or not name=value.
  for (const char* value : {"d.rh:x/en.rh", "d.rh:step=1/en.rh", "en.rh:step", "en.rh:=3", "en.rh:step="}) {
    const loader::RuinSpec spec = loader::parseRuinSpec(value);
    EXPECT_EQ(spec.path, value);
    EXPECT_TRUE(spec.assignments.empty()) << value;
  }
}

TEST_F(RuinSpecFiles, SplitsAtTheLastRhColonInAFolderNamedLikeASetting) {
  const std::string path = file("d.rh:x/en.rh");
  EXPECT_EQ(loader::parseRuinSpec(path).path, path);
  const loader::RuinSpec set = loader::parseRuinSpec(path + ":step=3");
  EXPECT_EQ(set.path, path);
  EXPECT_EQ(set.assignments, (std::vector<std::string>{"step=3"}));
  const std::string nested = file("a.rh:b=1/en.rh");
  EXPECT_EQ(loader::parseRuinSpec(nested + ":step=3").path, nested);
}

TEST_F(RuinSpecFiles, AnExistingFileIsThePathWhateverItsName) {
  const std::string odd = file("odd.rh:step=1");
  const loader::RuinSpec spec = loader::parseRuinSpec(odd);
  EXPECT_EQ(spec.path, odd);
  EXPECT_TRUE(spec.assignments.empty());
}

}  // namespace
}  // namespace ails::test
