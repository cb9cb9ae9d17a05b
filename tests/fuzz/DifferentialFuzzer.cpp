// libFuzzer target: the interpreter (the reference) against the JIT. An input
// is a header of kHeaderBytes run settings and a payload that is either .rh
// source or the decisions of the program generator (tests/dsl/ProgramGenerator,
// read by ByteChoices). A checked program runs twice in a row, as AILS calls a
// ruin heuristic, on small real instances with a small fuel, once per back end
// and once more in the interpreter from its canonical form. Every call must
// agree on status, fault site, fuel used (as DslRuin reports it), the selection
// in order and the random stream's position; any difference aborts, and so
// does a selection that is not distinct customers of the instance.

#include "dsl/DslRuin.h"
#include "solver/CvrplibReader.h"
#include "tests/dsl/DslTestSupport.h"
#include "tests/fuzz/ByteChoices.h"
#include "tests/fuzz/Finding.h"

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

namespace {

using namespace ails;
using ails::test::finding;
using ails::test::RunRecord;

constexpr int kCalls = 2;

// The header: byte 0 holds the payload kind (bit 0: 1 = generator decisions),
// the state of each call (bits 1-2, 3-4) and whether parameters take byte 5's
// value instead of their defaults (bit 5); bytes 1 and 2 the omega of each
// call; byte 3 the fuel; byte 4 the random seed.
constexpr std::size_t kHeaderBytes = 6;

struct RunPlan {
  bool generated;
  std::array<int, kCalls> states;
  std::array<int, kCalls> omegas;
  std::int64_t fuel;
  std::uint64_t seed;
  bool overrideParameters;
  int parameterByte;
};

RunPlan readPlan(const std::uint8_t* header) {
  RunPlan plan{};
  plan.generated = header[0] & 1;
  plan.states = {(header[0] >> 1) & 3, (header[0] >> 3) & 3};
  // Up to 128: more than the 100 customers of X-n101-k25, fewer than X-n148-k46's.
  plan.omegas = {1 + header[1] % 128, 1 + header[2] % 128};
  // Every budget up to 127 (to run out at each loop), then steps of 40 up to 5,208: sweeps
  // of all customers dozens of times over, while the interpreter's cost stays in milliseconds.
  plan.fuel = header[3] < 128 ? header[3] : 128 + (header[3] - 128) * 40;
  plan.seed = header[4];
  plan.overrideParameters = header[0] & 32;
  plan.parameterByte = header[5];
  return plan;
}

std::string describe(const RunPlan& plan) {
  return std::string(plan.generated ? "generated" : "source") + ", states " + std::to_string(plan.states[0]) + " " +
         std::to_string(plan.states[1]) + ", omegas " + std::to_string(plan.omegas[0]) + " " +
         std::to_string(plan.omegas[1]) + ", fuel " + std::to_string(plan.fuel) + ", seed " + std::to_string(plan.seed);
}

// Two X-n101-k25 states (after local search and greedy only), X-n148-k46 and
// X-n101-k25 without a dense distance matrix.
const std::deque<solver::StartingState>& states() {
  static const std::deque<solver::StartingState> all = [] {
    std::deque<solver::StartingState> s;
    const solver::Instance x101 = solver::readCvrplib(AILS_INSTANCES_DIR "/X-n101-k25.vrp");
    s.emplace_back(x101, 1, true);
    s.emplace_back(x101, 2, false);
    s.emplace_back(solver::readCvrplib(AILS_INSTANCES_DIR "/X-n148-k46.vrp"), 3, true);
    s.emplace_back(test::withoutDenseMatrix(x101), 4, true);
    return s;
  }();
  return all;
}

std::vector<dsl::ParamValue> parameters(const dsl::Program& program, const RunPlan& plan) {
  std::vector<dsl::ParamValue> values;
  for (const auto& p : program.params) {
    if (!plan.overrideParameters)
      values.push_back(p.defaultValue);
    else if (p.type == dsl::Type::Int)
      values.push_back(dsl::ParamValue::ofInt(plan.parameterByte % 9 - 4));
    else
      values.push_back(dsl::ParamValue::ofFloat((plan.parameterByte % 17 - 8) * 0.75));
  }
  return values;
}

std::vector<RunRecord> runCalls(const std::shared_ptr<const dsl::CheckedProgram>& program, loader::Backend backend,
                                const RunPlan& plan) {
  dsl::DslRuin ruin(program, loader::makeExecutable(program, backend), parameters(program->program, plan), plan.fuel,
                    "fuzz");
  solver::Random random(plan.seed);
  std::vector<RunRecord> records;
  for (int call = 0; call < kCalls; ++call) {
    solver::SelectionBuffer selected;
    ruin.select(states()[plan.states[call]].view(), plan.omegas[call], random, selected);
    const dsl::RunOutcome& outcome = ruin.lastOutcome();
    solver::Random after = random;
    records.push_back({outcome.status, outcome.site, outcome.fuelUsed, selected.toVector(), after.next()});
  }
  return records;
}

// What every run must select, whichever back end: distinct customers (no depot) of the instance.
void checkSelections(const std::vector<RunRecord>& records, const RunPlan& plan, const std::string& source) {
  for (int call = 0; call < kCalls; ++call) {
    std::vector<bool> seen(states()[plan.states[call]].instance.numNodes(), false);
    for (int c : records[call].selection) {
      if (c < 1 || c >= static_cast<int>(seen.size()) || seen[c])
        finding(
            "call " + std::to_string(call) + " selected " + std::to_string(c) + ": " + test::describe(records[call]),
            describe(plan) + "\n" + source);
      seen[c] = true;
    }
  }
}

void compare(const char* what, const std::vector<RunRecord>& reference, const std::vector<RunRecord>& other,
             const RunPlan& plan, const std::string& source) {
  if (reference == other) return;
  std::string detail = describe(plan) + "\n";
  for (int call = 0; call < kCalls; ++call)
    detail += "call " + std::to_string(call) + "\n  reference: " + test::describe(reference[call]) +
              "\n  other:     " + test::describe(other[call]) + "\n";
  finding(what, detail + source);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < kHeaderBytes) return 0;
  const RunPlan plan = readPlan(data);
  std::string source;
  if (plan.generated) {
    test::ByteChoices choices(data + kHeaderBytes, size - kHeaderBytes);
    source = test::generateProgram(choices);
  } else {
    source.assign(reinterpret_cast<const char*>(data) + kHeaderBytes, size - kHeaderBytes);
  }
  std::string errors;
  const auto program = test::compileText(source, &errors, "fuzz.rh");
  if (!program) {
    if (plan.generated) finding("generated program does not compile: " + errors, source);
    return 0;
  }
  const std::vector<RunRecord> interpreted = runCalls(program, loader::Backend::Interpreter, plan);
  checkSelections(interpreted, plan, source);
  compare("interpreter and JIT disagree", interpreted, runCalls(program, loader::Backend::Jit, plan), plan, source);
  const auto canonical = test::compileText(program->canonical, &errors, "canonical.rh");
  if (!canonical) finding("canonical form does not compile: " + errors, source);
  compare("the canonical form runs differently", interpreted, runCalls(canonical, loader::Backend::Interpreter, plan),
          plan, source);
  return 0;
}
