// libFuzzer target over the whole pipeline: parse, check, verify, format
// (which must round-trip), compile with the JIT, run on both back ends (which
// must agree). Any crash, sanitizer report or disagreement is a finding.

#include "dsl/DslRuin.h"
#include "dsl/Formatter.h"
#include "dsl/Parser.h"
#include "loader/HeuristicLoader.h"
#include "loader/ParameterBinding.h"
#include "solver/CvrplibReader.h"
#include "solver/StartingState.h"

#include <cstdio>
#include <cstdlib>

namespace {

using namespace ails;

struct Outcome {
  int status;
  int site;
  std::int64_t fuel;
  std::vector<int> selection;
  bool operator==(const Outcome&) const = default;
};

Outcome runOnce(const std::shared_ptr<const dsl::CheckedProgram>& program, loader::Backend backend,
                const solver::StartingState& state, int omega) {
  dsl::DslRuin ruin(program, loader::makeExecutable(program, backend),
                    loader::bindParameters(program->program, {}, "fuzz"), 20'000, "fuzz");
  solver::Random random(7);
  std::vector<int> selected;
  ruin.select(state.view(), omega, random, selected);
  const auto& o = ruin.lastOutcome();
  return {static_cast<int>(o.status), o.site, o.fuelUsed, selected};
}

[[noreturn]] void finding(const char* what, const std::string& source) {
  std::fprintf(stderr, "FINDING: %s\n---\n%s\n---\n", what, source.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const solver::StartingState state(solver::readCvrplib(AILS_INSTANCES_DIR "/X-n101-k25.vrp"), 1);
  const std::string source(reinterpret_cast<const char*>(data), size);
  const dsl::SourceFile file("fuzz.rh", source);
  dsl::Diagnostics diagnostics;
  const auto program = dsl::compileFrontEnd(file, diagnostics);
  if (!program) {
    if (diagnostics.empty()) finding("rejected without a diagnostic", source);
    (void)dsl::renderText(file, diagnostics.list());
    (void)dsl::renderJson(file, diagnostics.list());
    return 0;
  }
  // The canonical form parses, checks and is a fixed point.
  dsl::Diagnostics again;
  const auto reformatted = dsl::compileFrontEnd(dsl::SourceFile("canonical.rh", program->canonical), again);
  if (!reformatted) finding("canonical form does not compile", program->canonical);
  if (reformatted->canonical != program->canonical) finding("canonical form is not a fixed point", source);

  const int omega = 1 + static_cast<int>(size % 40);
  const Outcome interpreted = runOnce(program, loader::Backend::Interpreter, state, omega);
  const Outcome compiled = runOnce(program, loader::Backend::Jit, state, omega);
  if (!(interpreted == compiled)) finding("interpreter and JIT disagree", source);
  return 0;
}
