// Diagnostics are capped: the first kMaxKeptDiagnostics are kept and shown,
// the rest counted, in text and in JSON.

#include "dsl/Diagnostics.h"
#include "dsl/Frontend.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace ails::test {
namespace {

using namespace dsl;

TEST(DiagnosticsTest, AFileOfStraySemicolonsGivesTheFirstErrorsAndACount) {
  const std::size_t semicolons = 250 * 1024 - 20;
  const SourceFile file("semicolons.rh", "ruin x() {\n" + std::string(semicolons, ';') + "\n}\n");
  Diagnostics diagnostics;
  EXPECT_EQ(compileFrontEnd(file, diagnostics), nullptr);
  EXPECT_EQ(diagnostics.size(), semicolons);
  ASSERT_EQ(diagnostics.list().size(), kMaxKeptDiagnostics);
  EXPECT_EQ(diagnostics.notKept(), semicolons - kMaxKeptDiagnostics);

  const std::string text = renderText(file, diagnostics);
  EXPECT_LT(text.size(), 100'000u);
  const std::string last =
      "semicolons.rh: " + std::to_string(semicolons - kMaxKeptDiagnostics) + " more errors not shown\n";
  ASSERT_GE(text.size(), last.size());
  EXPECT_EQ(text.substr(text.size() - last.size()), last);
  EXPECT_EQ(text.find("semicolons.rh:2:101:"), std::string::npos);
  EXPECT_NE(text.find("semicolons.rh:2:100: error[E201]: expected a statement, found ';'"), std::string::npos);

  const std::string json = renderJson(file, diagnostics);
  EXPECT_LT(json.size(), 100'000u);
  const auto list = nlohmann::json::parse(json);
  ASSERT_EQ(list.size(), kMaxKeptDiagnostics + 1);
  EXPECT_EQ(list[0]["code"], "E201");
  EXPECT_EQ(list.back()["severity"], "note");
  EXPECT_EQ(list.back()["count"], semicolons - kMaxKeptDiagnostics);
  EXPECT_EQ(list.back()["message"], std::to_string(semicolons - kMaxKeptDiagnostics) + " more errors not shown");
}

TEST(DiagnosticsTest, UnderTheCapNothingIsAdded) {
  const SourceFile file("x.rh", "ruin x() { ; }");
  Diagnostics diagnostics;
  compileFrontEnd(file, diagnostics);
  ASSERT_EQ(diagnostics.size(), 1u);
  EXPECT_EQ(diagnostics.notKept(), 0u);
  EXPECT_EQ(renderBrief(file, diagnostics), "1:12: error[E201]: expected a statement, found ';'\n");
  EXPECT_EQ(nlohmann::json::parse(renderJson(file, diagnostics)).size(), 1u);
}

TEST(DiagnosticsTest, ARepeatIsDroppedAlsoPastTheCap) {
  Diagnostics diagnostics;
  for (std::uint32_t i = 0; i < kMaxKeptDiagnostics + 10; ++i) {
    diagnostics.error("E201", {i, i + 1}, "unclosed '{'");
    diagnostics.error("E201", {i, i + 1}, "unclosed '{'");
  }
  EXPECT_EQ(diagnostics.size(), kMaxKeptDiagnostics + 10);
  EXPECT_EQ(diagnostics.notKept(), 10u);
}

}  // namespace
}  // namespace ails::test
