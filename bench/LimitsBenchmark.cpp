// The largest programs the front end accepts, in several shapes: what each
// costs to compile (its size, the tier CompileTier.h picks, milliseconds) and
// one call at the default fuel under the JIT and the interpreter. Each shape
// is one statement repeated inside `while true`, as many times as the limits
// allow (program size, nesting, file size), so that the call runs until its
// fuel is gone: the worst a heuristic can do to the solver per call.
//
//   ./build/bin/limits_benchmark [--instances-dir DIR]   (DIR holds X/X-n1001-k43.vrp)

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "dsl/DslRuin.h"
#include "jit/Jit.h"
#include "loader/HeuristicLoader.h"
#include "loader/ProgramLoader.h"
#include "solver/CvrplibReader.h"
#include "solver/StartingState.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace ails;
using Clock = std::chrono::steady_clock;

struct Shape {
  const char* name;
  std::function<std::string(int)> body;  // the loop body for a repeat count
};

std::string repeat(const std::string& line, int times) {
  std::string text;
  for (int i = 0; i < times; ++i) text += "        " + line + "\n";
  return text;
}

std::string nested(const std::string& open, const std::string& inner, int depth) {
  std::string text;
  for (int i = 0; i < depth; ++i) text += open + " {\n";
  text += inner + "\n";
  for (int i = 0; i < depth; ++i) text += "}\n";
  return text;
}

const std::vector<Shape> kShapes = {
    {"select lines", [](int n) { return repeat("b = select(random_customer())", n); }},
    {"if statements", [](int n) { return repeat("if x > 0.5 { x = x + 1.0 }", n); }},
    {"array cells", [](int n) { return repeat("a[random_customer()] = a[random_customer()] + 1", n); }},
    {"math calls", [](int n) { return repeat("x = exp(log(x + 1.0)) - atan2(x, 2.0)", n); }},
    {"offers",
     [](int n) { return repeat("offer(random_customer(), random_float())", n) + "        i = select_best(0)\n"; }},
    {"for loops", [](int n) { return repeat("for j in range(0, 3) { i += j }", n); }},
    {"else-if chain",
     [](int n) {
       std::string text = "        if i == 0 { x = 1.0 }";
       for (int k = 1; k < n; ++k)
         text += " else if i == " + std::to_string(k) + " { x = " + std::to_string(k) + ".0 }";
       return text + "\n        i = random_int(0, " + std::to_string(n) + ")\n";
     }},
    {"nested ifs (max depth), repeated",
     [](int n) {
       std::string text;
       for (int r = 0; r < n; ++r) text += nested("if x < 2.0", "x = x * 0.5", 20);
       return text;
     }},
    {"nested loops", [](int n) { return nested("for j in range(0, 2)", "i += 1", n); }},
};

std::string program(const Shape& shape, int n) {
  return "ruin limits_probe() {\n    let x = 0.5\n    let i = 7\n    let b = false\n    let a = array(0)\n"
         "    while true {\n" +
         shape.body(n) + "    }\n}\n";
}

bool checks(const std::string& text) {
  dsl::Diagnostics diagnostics;
  return dsl::compileFrontEnd(dsl::SourceFile("limits_probe.rh", text), diagnostics) != nullptr;
}

// The largest repeat count the front end accepts (checks(n) is monotone).
int largest(const Shape& shape) {
  int lo = 1, hi = 2;
  while (checks(program(shape, hi))) lo = hi, hi *= 2;
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (checks(program(shape, mid)) ? lo : hi) = mid;
  }
  return lo;
}

double msToCompile(const std::shared_ptr<const dsl::CheckedProgram>& program) {
  const auto start = Clock::now();
  auto code = jit::compileWithJit(program, std::chrono::hours(1));
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

double msPerCall(const std::shared_ptr<const dsl::CheckedProgram>& program, std::unique_ptr<dsl::Executable> code,
                 const solver::StartingState& state) {
  dsl::DslRuin ruin(program, std::move(code), {}, dsl::kDefaultFuel, "limits_probe");
  solver::Random random(3);
  solver::SelectionBuffer selected;
  const auto start = Clock::now();
  ruin.select(state.view(), 10, random, selected);
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  std::string instancesDir = "../shared/instances";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--instances-dir") == 0) instancesDir = argv[i + 1];
  solver::StartingState state(solver::readCvrplib(instancesDir + "/X/X-n1001-k43.vrp"), 1);
  jit::compileWithJit(loader::checkSource("ruin warm_up() { }\n", "warm_up.rh"));  // starts the engine

  std::printf("The largest programs within the limits, in `while true`; one call at fuel %lld on X-n1001-k43\n\n",
              static_cast<long long>(dsl::kDefaultFuel));
  std::printf(
      "| shape | repeats | bytes | nodes | loops | loop depth | tier | compile ms | jit ms/call | "
      "interp ms/call |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for (const auto& shape : kShapes) {
    const int n = largest(shape);
    const std::string text = program(shape, n);
    const auto checked = loader::checkSource(text, "limits_probe.rh");
    const jit::CompilePlan plan = jit::planCompile(checked->program);
    const double compileMs = msToCompile(checked);
    const double jitMs = msPerCall(checked, jit::compileWithJit(checked, std::chrono::hours(1)), state);
    const double interpMs = msPerCall(checked, loader::makeExecutable(checked, loader::Backend::Interpreter), state);
    std::printf("| %s | %d | %zu | %d | %d | %d | %s | %.0f | %.0f | %.0f |\n", shape.name, n, text.size(), plan.nodes,
                plan.loops, plan.loopDepth, jit::tierName(plan.tier), compileMs, jitMs, interpMs);
    std::fflush(stdout);
  }

  std::printf("\nThe shipped heuristics\n\n| heuristic | nodes | loops | loop depth | tier | compile ms |\n");
  std::printf("|---|---|---|---|---|---|\n");
  for (const auto& entry : std::filesystem::directory_iterator(std::string(AILS_SOURCE_DIR) + "/heuristics")) {
    const auto checked = loader::loadProgram(entry.path().string());
    const jit::CompilePlan plan = jit::planCompile(checked->program);
    std::printf("| %s | %d | %d | %d | %s | %.1f |\n", entry.path().filename().c_str(), plan.nodes, plan.loops,
                plan.loopDepth, jit::tierName(plan.tier), msToCompile(checked));
  }

  std::printf("\nCompile time against size: ms (tier) at a fraction of the largest repeat count\n\n");
  std::printf("| shape | 1/16 | 1/8 | 1/4 | 1/2 | 1 |\n|---|---|---|---|---|---|\n");
  for (const auto& shape : kShapes) {
    const int n = largest(shape);
    std::printf("| %s |", shape.name);
    for (int divisor : {16, 8, 4, 2, 1}) {
      const auto checked = loader::checkSource(program(shape, std::max(1, n / divisor)), "limits_probe.rh");
      const double ms = msToCompile(checked);
      std::printf(" %.0f (%s) |", ms, jit::tierName(jit::planCompile(checked->program).tier));
    }
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

// --version; an input error (a missing instance) is a message and exit 2, any other exception exit 3, never a crash.
int main(int argc, char** argv) {
  if (ails::app::printedVersion(argc, argv, "limits_benchmark")) return 0;
  return ails::app::runReportingErrors([&] { return run(argc, argv); });
}
