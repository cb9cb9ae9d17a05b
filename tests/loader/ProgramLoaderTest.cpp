#include "loader/ProgramLoader.h"

#include "solver/InputError.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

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

std::string inputErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const solver::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProgramLoaderTest, ReadsAFileOnlyUpToOneBytePastTheLimitAndTellsItsRealSize) {
  const auto path = std::filesystem::temp_directory_path() / "ails-loader-test-large.rh";
  const std::size_t size = 40 * dsl::kMaxSourceBytes;
  {
    std::ofstream out(path, std::ios::binary);
    out << std::string(size, '#');
  }
  const dsl::SourceFile file = loader::readHeuristicSource(path.string());
  EXPECT_EQ(file.text().size(), dsl::kMaxSourceBytes + 1);
  EXPECT_EQ(file.size(), size);
  const std::string message = "file is " + std::to_string(size) + " bytes; a heuristic may have at most " +
                              std::to_string(dsl::kMaxSourceBytes);
  EXPECT_NE(inputErrorOf([&] { loader::loadProgram(path.string()); }).find("error[E101]: " + message),
            std::string::npos);
  EXPECT_EQ(inputErrorOf([&] { loader::readHeuristicFile(path.string()); }), path.string() + ": " + message);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace ails::test
