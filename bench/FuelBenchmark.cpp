// What a unit of fuel costs: ns per unit for loops whose bodies do one kind of
// work each (plain arithmetic, libm calls, distances, random draws, array
// cells, the candidate pool, nested loops), under the JIT and the interpreter,
// on a dense-matrix instance and on one whose distances are computed. A call
// that runs out of fuel costs at most (the table's worst ns per unit) x fuel,
// plus its fixed cost; the last table runs the worst body at the default fuel.
//
//   ./build/bin/fuel_benchmark [--instances-dir DIR] [--fuel F]
//
// DIR holds X/X-n1001-k43.vrp and AGS/Antwerp1.vrp (default ../shared/instances).

#include "app/ErrorReporting.h"
#include "app/Version.h"
#include "dsl/DslRuin.h"
#include "loader/HeuristicLoader.h"
#include "loader/ProgramLoader.h"
#include "solver/CvrplibReader.h"
#include "solver/StartingState.h"

#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace ails;

struct Body {
  const char* name;
  const char* statement;  // repeated in the loop body
  int repeats;
};

// Every body runs in `while true`, after these declarations.
const char* kDeclarations =
    "    let x = 0.5\n    let i = 7\n    let b = false\n    let a = array(0)\n    let c = random_customer()\n";

const std::vector<Body> kBodies = {
    {"float arithmetic", "x = x * 0.999 + 0.25", 50},
    {"int arithmetic", "i = (i * 31 + 7) % 1000003", 50},
    {"comparisons, and/or", "b = (x < 0.3 and i > 5) or not b", 50},
    {"if/else", "if x > 0.5 { x = x - 0.1 } else { x = x + 0.2 }", 50},
    {"exp", "x = exp(-x)", 50},
    {"log", "x = log(x + 2.0)", 50},
    {"pow", "x = pow(x + 1.5, 0.37)", 50},
    {"atan2", "x = atan2(x, 1.5)", 50},
    {"sqrt", "x = sqrt(x + 1.0)", 50},
    {"dist (random pairs)", "x = dist(random_customer(), random_customer())", 50},
    {"random_float", "x = random_float()", 50},
    {"random_int", "i = random_int(1, 1000)", 50},
    {"array cells (random)", "a[random_customer()] += 1", 50},
    {"next/route_of walk", "c = next(c)\n        if is_depot(c) { c = random_customer() }", 25},
    {"select", "b = select(random_customer())", 50},
    {"offer + select_best", "offer(random_customer(), random_float())", 50},
    {"empty nested for", "for j in range(0, 0) { }", 50},
    {"empty nested while", "while false { }", 50},
    {"neighbours loop", "for n in neighbours(c) { i += 1 }", 1},
    {"route_customers loop", "for n in route_customers(random_route()) { i += 1 }", 1},
};

std::string program(const Body& body) {
  std::string text = "ruin fuel_probe() {\n" + std::string(kDeclarations) + "    while true {\n";
  for (int r = 0; r < body.repeats; ++r) text += "        " + std::string(body.statement) + "\n";
  // The pool holds 4(n+1) offers: empty it before it fills.
  if (std::strstr(body.statement, "offer")) text += "        i = select_best(0)\n";
  return text + "    }\n}\n";
}

struct Measure {
  double nsPerUnit = 0;
  double msPerCall = 0;
};

Measure measure(const std::string& text, loader::Backend backend, const solver::StartingState& state,
                std::int64_t fuel) {
  auto checked = loader::checkSource(text, "fuel_probe.rh");
  dsl::DslRuin ruin(checked, loader::makeExecutable(checked, backend), {}, fuel, "fuel_probe");
  solver::Random random(7);
  solver::SelectionBuffer selected;
  const solver::SolutionView view = state.view();
  ruin.select(view, 10, random, selected);  // binds the instance outside the measurement
  std::int64_t units = 0;
  int calls = 0;
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0;
  while (seconds < 0.3 || calls < 2) {
    selected.clear();
    ruin.select(view, 10, random, selected);
    units += ruin.lastOutcome().fuelUsed;
    ++calls;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  return {seconds * 1e9 / static_cast<double>(units), seconds * 1e3 / calls};
}

}  // namespace

namespace {

int run(int argc, char** argv) {
  std::string instancesDir = "../shared/instances";
  std::int64_t fuel = 2'000'000;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--instances-dir") == 0) instancesDir = argv[i + 1];
    if (std::strcmp(argv[i], "--fuel") == 0) fuel = std::stoll(argv[i + 1]);
  }
  const std::vector<std::string> instances = {"X/X-n1001-k43.vrp", "AGS/Antwerp1.vrp"};
  std::vector<std::unique_ptr<solver::StartingState>> states;
  for (const auto& name : instances)
    states.push_back(std::make_unique<solver::StartingState>(solver::readCvrplib(instancesDir + "/" + name), 1));

  std::printf("ns per unit of fuel, each call run to R1 at %lld fuel\n\n", static_cast<long long>(fuel));
  std::printf("| loop body | jit X-n1001 | interp X-n1001 | jit Antwerp1 | interp Antwerp1 |\n|---|---|---|---|---|\n");
  double worst = 0;
  std::string worstText, worstName;
  for (const auto& body : kBodies) {
    const std::string text = program(body);
    std::printf("| %s |", body.name);
    for (const auto& state : states)
      for (auto backend : {loader::Backend::Jit, loader::Backend::Interpreter}) {
        if (backend == loader::Backend::Jit && !loader::jitAvailable()) {
          std::printf(" - |");
          continue;
        }
        const Measure m = measure(text, backend, *state, fuel);
        std::printf(" %.2f |", m.nsPerUnit);
        if (m.nsPerUnit > worst) worst = m.nsPerUnit, worstText = text, worstName = body.name;
      }
    std::printf("\n");
    std::fflush(stdout);
  }
  std::printf("\nWorst: %.2f ns per unit (%s)\n\n", worst, worstName.c_str());
  std::printf("One call of the worst body at the default fuel (%lld)\n\n", static_cast<long long>(dsl::kDefaultFuel));
  std::printf("| instance | back end | ms per call |\n|---|---|---|\n");
  for (std::size_t s = 0; s < states.size(); ++s)
    for (auto backend : {loader::Backend::Jit, loader::Backend::Interpreter}) {
      if (backend == loader::Backend::Jit && !loader::jitAvailable()) continue;
      const Measure m = measure(worstText, backend, *states[s], dsl::kDefaultFuel);
      std::printf("| %s | %s | %.0f |\n", instances[s].c_str(), std::string(loader::backendName(backend)).c_str(),
                  m.msPerCall);
    }
  return 0;
}

}  // namespace

// --version; an input error (a missing instance) is a message and exit 2, any other exception exit 3, never a crash.
int main(int argc, char** argv) {
  if (ails::app::printedVersion(argc, argv, "fuel_benchmark")) return 0;
  return ails::app::runReportingErrors([&] { return run(argc, argv); });
}
