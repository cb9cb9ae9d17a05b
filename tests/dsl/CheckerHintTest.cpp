// "Did you mean" hints: found for a typo, and cheap however many names a
// program declares and misspells.

#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <chrono>

namespace ails::test {
namespace {

std::string errorsOf(const std::string& text) {
  std::string errors;
  EXPECT_EQ(compileText(text, &errors), nullptr) << "accepted: " << text.substr(0, 300);
  return errors;
}

TEST(CheckerHintTest, ATypoGetsTheNearestName) {
  const char* prefix = "ruin x() {\n    let radius = 1.0\n    let centre = random_customer()\n";
  EXPECT_NE(errorsOf(std::string(prefix) + "    radius = radus + 1.0\n}\n").find("did you mean 'radius'?"),
            std::string::npos);
  EXPECT_NE(errorsOf(std::string(prefix) + "    select(cetnre)\n}\n").find("did you mean 'centre'?"),
            std::string::npos);
  EXPECT_NE(errorsOf(std::string(prefix) + "    select(randm_customer())\n}\n").find("did you mean 'random_customer'?"),
            std::string::npos);
  EXPECT_NE(
      errorsOf(std::string(prefix) + "    for c in neighbors(centre) { }\n}\n").find("did you mean 'neighbours'?"),
      std::string::npos);
  // Three edits away is no hint.
  EXPECT_EQ(errorsOf(std::string(prefix) + "    radius = rdsx + 1.0\n}\n").find("did you mean"), std::string::npos);
}

std::string longName(char first, int i) {
  std::string name = first + std::to_string(10000 + i);
  return name + std::string(64 - name.size(), 'q');
}

// 1,700 declared names and 1,800 unknown ones, all 64 characters and one edit
// apart: hints for the errors that are shown, in well under a second.
TEST(CheckerHintTest, ManyLongNamesCheckQuickly) {
  std::string text = "ruin x() {\n";
  for (int i = 0; i < 1700; ++i) text += "let " + longName('v', i) + " = 0\n";
  for (int line = 0; line < 18; ++line) {
    text += "let w" + std::to_string(line) + " = " + longName('u', line * 100);
    for (int i = 1; i < 100; ++i) text += " + " + longName('u', line * 100 + i);
    text += "\n";
  }
  text += "}\n";
  ASSERT_LE(text.size(), dsl::kMaxSourceBytes);
  const auto start = std::chrono::steady_clock::now();
  const std::string errors = errorsOf(text);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);
  EXPECT_NE(errors.find("unknown name '" + longName('u', 0) + "'; did you mean '" + longName('v', 0) + "'?"),
            std::string::npos);
  EXPECT_NE(errors.find("1700 more errors not shown"), std::string::npos);
}

}  // namespace
}  // namespace ails::test
