#include "dsl/Formatter.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::test {
namespace {

using namespace dsl;

std::vector<std::shared_ptr<const CheckedProgram>> shippedHeuristics() {
  std::vector<std::shared_ptr<const CheckedProgram>> programs;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AILS_SOURCE_DIR) + "/heuristics")) {
    if (entry.path().extension() != ".rh") continue;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    std::string errors;
    programs.push_back(compileText(text.str(), &errors, entry.path().filename()));
    EXPECT_TRUE(programs.back()) << entry.path() << ":\n" << errors;
  }
  return programs;
}

TEST(Formatter, PrintsTheCanonicalFormUnderAGivenName) {
  const auto program = compileText("ruin spread_out(step: float = 2) { select(random_customer()) # one\n}");
  ASSERT_TRUE(program);
  EXPECT_EQ(format(program->program, "h"), "ruin h(step: float = 2.0) {\n    select(random_customer())\n}\n");
  EXPECT_EQ(format(program->program, "spread_out"), format(program->program));
}

// The evolution archive's duplicate check compares identities (the canonical
// form under the name "h") with those of earlier runs, which were made by
// replacing the name in the canonical text.
TEST(Formatter, UnderTheIdentityNameEqualsTheCanonicalTextWithItsNameReplaced) {
  const auto programs = shippedHeuristics();
  ASSERT_GE(programs.size(), 7u);
  for (const auto& program : programs) {
    ASSERT_TRUE(program);
    const std::string& name = program->program.name;
    const std::string renamed = "ruin h" + program->canonical.substr(std::string("ruin ").size() + name.size());
    EXPECT_EQ(format(program->program, "h"), renamed) << name;
    EXPECT_EQ(format(program->program, name), program->canonical) << name;
  }
}

}  // namespace
}  // namespace ails::test
