// ns per ruin call: the C++ built-ins against their .rh versions under the
// JIT and under the interpreter, at omega 10/30/60, on a solution built as
// AILS builds its first one (greedy + local search). `empty` is a call's fixed
// cost: a heuristic that returns at once, in C++ and in .rh.
//
//   ./build/bin/ruin_benchmark [--instances-dir DIR] [google benchmark flags]
//
// DIR holds X/X-n1001-k43.vrp and AGS/Antwerp1.vrp (default ../shared/instances).

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "dsl/Frontend.h"
#include "loader/HeuristicLoader.h"
#include "solver/BuiltinRuins.h"
#include "solver/CvrplibReader.h"
#include "solver/StartingState.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <memory>

namespace {

using namespace ails;

std::string instancesDir = "../shared/instances";

const solver::StartingState& state(const std::string& name) {
  static std::map<std::string, std::unique_ptr<solver::StartingState>> states;
  auto& s = states[name];
  if (!s) s = std::make_unique<solver::StartingState>(solver::readCvrplib(instancesDir + "/" + name), 1);
  return *s;
}

enum class Kind { Builtin, Jit, Interpreter };

class EmptyRuin : public solver::RuinHeuristic {
 public:
  std::string name() const override { return "empty"; }
  int select(const solver::SolutionView&, int, solver::Random&, solver::SelectionBuffer&) override { return 0; }
};

std::unique_ptr<solver::RuinHeuristic> makeEmpty(Kind kind) {
  if (kind == Kind::Builtin) return std::make_unique<EmptyRuin>();
  dsl::Diagnostics diagnostics;
  auto program = dsl::compileFrontEnd(dsl::SourceFile("empty.rh", "ruin empty() {\n    return\n}\n"), diagnostics);
  const loader::Backend backend = kind == Kind::Jit ? loader::Backend::Jit : loader::Backend::Interpreter;
  return std::make_unique<dsl::DslRuin>(program, loader::makeExecutable(program, backend),
                                        std::vector<dsl::ParamValue>{}, dsl::kDefaultFuel, "empty");
}

std::unique_ptr<solver::RuinHeuristic> make(const std::string& heuristic, Kind kind) {
  if (heuristic == "empty") return makeEmpty(kind);
  if (kind == Kind::Builtin) return solver::makeBuiltinRuin(heuristic);
  return loader::loadDslRuin(std::string(AILS_SOURCE_DIR) + "/heuristics/" + heuristic + ".rh",
                             kind == Kind::Jit ? loader::Backend::Jit : loader::Backend::Interpreter,
                             dsl::kDefaultFuel);
}

void ruinCall(benchmark::State& bench, const std::string& instance, const std::string& heuristic, Kind kind) {
  const solver::StartingState& s = state(instance);
  auto ruin = make(heuristic, kind);
  const int omega = static_cast<int>(bench.range(0));
  const solver::SolutionView view = s.view();
  solver::Random random(42);
  solver::SelectionBuffer selected;
  selected.reserve(s.instance.numNodes());
  for (auto _ : bench) {
    selected.clear();
    ruin->select(view, omega, random, selected);
    benchmark::DoNotOptimize(selected.data());
  }
}

void registerAll() {
  for (const char* instance : {"X/X-n1001-k43.vrp", "AGS/Antwerp1.vrp"})
    for (const char* heuristic : {"empty", "concentric", "sequential"})
      for (const auto& [kind, label] :
           {std::pair{Kind::Builtin, "cpp"}, std::pair{Kind::Jit, "jit"}, std::pair{Kind::Interpreter, "interp"}}) {
        const std::string name = std::string(heuristic) + "/" + label + "/" +
                                 std::string(instance).substr(std::string(instance).find('/') + 1);
        benchmark::RegisterBenchmark(name.c_str(), ruinCall, std::string(instance), std::string(heuristic), kind)
            ->Arg(10)
            ->Arg(30)
            ->Arg(60)
            ->Unit(benchmark::kNanosecond);
      }
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--instances-dir") == 0) {
      instancesDir = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      break;
    }
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace

// --version; an input error (a missing instance) is a message and exit 2, any other exception exit 3, never a crash.
int main(int argc, char** argv) {
  if (ails::app::printedVersion(argc, argv, "ruin_benchmark")) return 0;
  return ails::app::runReportingErrors([&] { return run(argc, argv); });
}
