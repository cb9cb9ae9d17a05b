// Golden files: tests/dsl/golden/NAME.rh with NAME.expected holding either
// the diagnostics (`line:col: error[E..]: message`) or the outcome of one run
// on X-n101-k25 (greedy + local search, seed 1), on both back ends. A first
// line `# run: omega=N seed=S fuel=F` sets the run; AILS_UPDATE_GOLDEN=1
// rewrites the expectations (review the diff before committing).

#include "dsl/DslRuin.h"
#include "tests/dsl/DslTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::test {
namespace {

using namespace dsl;
namespace fs = std::filesystem;

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RunSettings {
  int omega = 10;
  std::uint64_t seed = 1;
  std::int64_t fuel = 100'000;
};

RunSettings settingsOf(const std::string& text) {
  RunSettings r;
  if (text.rfind("# run:", 0) != 0) return r;
  std::istringstream line(text.substr(6, text.find('\n') - 6));
  for (std::string item; line >> item;) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    const long long value = std::stoll(item.substr(eq + 1));
    if (key == "omega") r.omega = static_cast<int>(value);
    if (key == "seed") r.seed = static_cast<std::uint64_t>(value);
    if (key == "fuel") r.fuel = value;
  }
  return r;
}

std::string outcomeText(const RunRecord& r, const CheckedProgram& program) {
  std::string s = std::string("status: ") + statusCode(r.status);
  if (r.status != RuntimeStatus::Ok) {
    const LineColumn at = program.file.locate(program.program.sites[r.site].begin);
    s += " at " + std::to_string(at.line) + ":" + std::to_string(at.column);
  }
  s += "\nselection:";
  for (int c : r.selection) s.append(" ").append(std::to_string(c));
  return s + "\n";
}

std::vector<loader::Backend> backends() {
  std::vector<loader::Backend> all{loader::Backend::Interpreter};
  if (loader::jitAvailable()) all.push_back(loader::Backend::Jit);
  return all;
}

const fs::path kGoldenFolder = fs::path(AILS_SOURCE_DIR) / "tests/dsl/golden";

// The names of the golden programs, sorted so that the test order does not depend on the file system.
std::vector<std::string> goldenNames() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kGoldenFolder))
    if (entry.path().extension() == ".rh") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

const solver::StartingState& x101State() {
  static const solver::StartingState state(readInstance("X-n101-k25.vrp"), 1, true);
  return state;
}

class GoldenTest : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenTest, MatchesOnBothBackEnds) {
  const fs::path path = kGoldenFolder / (GetParam() + ".rh");
  const fs::path expectedPath = kGoldenFolder / (GetParam() + ".expected");
  const std::string text = slurp(path);
  std::string errors;
  const auto program = compileText(text, &errors, path.filename().string());
  std::vector<std::string> outcomes;
  if (!program) {
    outcomes.push_back(errors);
  } else {
    const RunSettings run = settingsOf(text);
    for (const auto backend : backends())
      outcomes.push_back(outcomeText(runOn(program, backend, x101State(), run.omega, run.seed, run.fuel), *program));
  }
  if (std::getenv("AILS_UPDATE_GOLDEN")) {
    std::ofstream(expectedPath, std::ios::binary) << outcomes[0];
    return;
  }
  ASSERT_TRUE(fs::exists(expectedPath)) << expectedPath << " is missing (run with AILS_UPDATE_GOLDEN=1)";
  const std::string expected = slurp(expectedPath);
  for (const auto& got : outcomes) EXPECT_EQ(got, expected) << path;
}

INSTANTIATE_TEST_SUITE_P(Files, GoldenTest, ::testing::ValuesIn(goldenNames()),
                         [](const auto& info) { return info.param; });

TEST(GoldenFolder, HoldsMoreThanThirtyPrograms) { EXPECT_GT(goldenNames().size(), 30u); }

// A shipped heuristic rewritten with helpers selects what the original selects.
TEST(GoldenFolder, TheRouteStringsRewrittenWithHelpersSelectAsTheOriginal) {
  const auto original = compileText(slurp(fs::path(AILS_SOURCE_DIR) / "heuristics/evolved_route_strings.rh"));
  const auto rewritten = compileText(slurp(kGoldenFolder / "ok_route_strings_helpers.rh"));
  ASSERT_TRUE(original && rewritten);
  EXPECT_EQ(rewritten->program.helpers.size(), 3u);
  for (const auto backend : {loader::Backend::Interpreter, loader::Backend::Jit}) {
    if (backend == loader::Backend::Jit && !loader::jitAvailable()) continue;
    for (int omega : {5, 25, 60})
      for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        const RunRecord a = runOn(original, backend, x101State(), omega, seed, 1'000'000);
        const RunRecord b = runOn(rewritten, backend, x101State(), omega, seed, 1'000'000);
        EXPECT_EQ(a.selection, b.selection) << omega << " " << seed;
        EXPECT_EQ(a.randomAfter, b.randomAfter);
      }
  }
}

}  // namespace
}  // namespace ails::test
