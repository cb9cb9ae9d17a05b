#include "loader/ProgramLoader.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace ails::test {
namespace {

std::string errorOf(const std::string& source) {
  try {
    loader::checkSource(source, "bad.rh");
  } catch (const solver::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProgramLoaderTest, ChecksSourceText) {
  const auto program = loader::checkSource("ruin h() {\n  select(random_customer())\n}\n", "h.rh");
  ASSERT_TRUE(program);
  EXPECT_EQ(program->program.name, "h");
  EXPECT_EQ(program->file.name(), "h.rh");
}

TEST(ProgramLoaderTest, AnErrorCarriesEveryDiagnosticWithItsLocation) {
  const std::string error = errorOf("ruin h() {\n  select(nobody)\n  x = 1\n}\n");
  EXPECT_EQ(error.rfind("2 error(s) in bad.rh\n", 0), 0u) << error;
  EXPECT_NE(error.find("bad.rh:2:"), std::string::npos) << error;
  EXPECT_NE(error.find("bad.rh:3:"), std::string::npos) << error;
}

TEST(ProgramLoaderTest, MissingFilesAndFoldersAreInputErrors) {
  const auto folder = std::filesystem::temp_directory_path();
  EXPECT_THROW(loader::loadProgram((folder / "no-such-heuristic.rh").string()), solver::InputError);
  EXPECT_THROW(loader::readHeuristicFile(folder.string()), solver::InputError);
}

TEST(ProgramLoaderTest, ReadsAFileOnlyUpToOneBytePastTheLimit) {
  const auto path = std::filesystem::temp_directory_path() / "ails-loader-test-large.rh";
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(dsl::kMaxSourceBytes + 100, '#');
  }
  EXPECT_EQ(loader::readHeuristicFile(path.string()).size(), dsl::kMaxSourceBytes + 1);
  EXPECT_THROW(loader::loadProgram(path.string()), solver::InputError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ails::test
