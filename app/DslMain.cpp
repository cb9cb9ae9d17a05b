// `ails-dsl`: check, run, inspect and format ruin heuristics written in the
// .rh language.

#include "app/ErrorReporting.h"
#include "app/OptionChecks.h"
#include "app/Version.h"
#include "dsl/Formatter.h"
#include "dsl/Parser.h"
#include "dsl/Reference.h"
#include "loader/HeuristicLoader.h"
#include "loader/ParameterBinding.h"
#include "loader/ProgramLoader.h"
#include "solver/CvrplibReader.h"
#include "solver/InputError.h"
#include "solver/StartingState.h"
#ifdef AILS_HAVE_JIT
#include "jit/Jit.h"
#endif

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>

namespace {

using namespace ails;

// check: exit 0 when every file is clean, 1 with all diagnostics otherwise.
int runCheck(const std::vector<std::string>& files, const std::string& format) {
  bool clean = true;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& path : files) {
    const dsl::SourceFile file = loader::readHeuristicSource(path);
    dsl::Diagnostics diagnostics;
    dsl::compileFrontEnd(file, diagnostics);
    clean &= diagnostics.empty();
    if (format == "json") {
      for (auto& d : nlohmann::json::parse(dsl::renderJson(file, diagnostics))) all.push_back(d);
    } else {
      std::cerr << dsl::renderText(file, diagnostics);
      if (diagnostics.empty()) std::cout << path << ": ok\n";
    }
  }
  if (format == "json") std::cout << all.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << '\n';
  return clean ? 0 : 1;
}

constexpr const char* kRunSchema = "ails-dsl-run/1";

struct RunArgs {
  std::string file;
  std::string instance;
  int omega = 30;
  std::uint64_t seed = 1;
  std::string backend = "auto";
  std::vector<std::string> params;
  long long fuel = dsl::kDefaultFuel;
  bool json = false;
};

int runOnce(const RunArgs& a) {
  const solver::StartingState state(solver::readCvrplib(a.instance), a.seed);
  const solver::Instance& instance = state.instance;
  const solver::WorkingSolution& solution = state.solution;
  solver::Random random(a.seed);

  auto program = loader::loadProgram(a.file);
  dsl::DslRuin ruin(program, loader::makeExecutable(program, loader::parseBackend(a.backend)),
                    loader::bindParameters(program->program, a.params, "--param"), a.fuel, program->program.name);
  solver::SelectionBuffer selected;
  ruin.select(state.view(), a.omega, random, selected);
  const dsl::RunOutcome& outcome = ruin.lastOutcome();
  if (a.json) {
    nlohmann::json j;
    j["schema"] = kRunSchema;
    j["heuristic"] = program->program.name;
    j["instance"] = instance.name();
    j["omega"] = a.omega;
    j["seed"] = a.seed;
    j["backend"] = std::string(loader::backendName(loader::parseBackend(a.backend)));
    j["solution_cost"] = solution.cost();
    j["selection"] = selected.toVector();
    j["status"] = outcome.status == dsl::RuntimeStatus::Ok ? "ok" : dsl::statusCode(outcome.status);
    j["fault"] = outcome.status == dsl::RuntimeStatus::Ok ? "" : ruin.describe(outcome);
    j["fuel_used"] = outcome.fuelUsed;
    std::cout << app::jsonLine(j) << std::endl;
  } else {
    std::cout << "solution: " << instance.name() << ", cost " << solution.cost() << ", " << solution.numRoutes()
              << " routes (greedy + local search, seed " << a.seed << ")\n";
    std::cout << "selection (" << selected.size() << " of omega " << a.omega << "):";
    for (int c : selected) std::cout << ' ' << c;
    std::cout << "\nstatus: " << ruin.describe(outcome) << "\nfuel used: " << outcome.fuelUsed << '\n';
  }
  return outcome.status == dsl::RuntimeStatus::Ok ? 0 : 1;
}

int runIr(const std::string& path) {
#ifdef AILS_HAVE_JIT
  std::cout << jit::optimisedIr(*loader::loadProgram(path));
  return 0;
#else
  (void)path;
  throw solver::InputError("ir: this build has no JIT (LLVM 16 was not found)");
#endif
}

// fmt: the canonical form on stdout, or in place with --write. Needs only a
// syntactically valid file.
int runFormat(const std::string& path, bool write) {
  const dsl::SourceFile file = loader::readHeuristicSource(path);
  dsl::Diagnostics diagnostics;
  const auto program = dsl::checkSize(file, diagnostics) ? dsl::parse(file, diagnostics) : std::nullopt;
  if (!program) {
    std::cerr << dsl::renderText(file, diagnostics);
    return 1;
  }
  const std::string canonical = dsl::format(*program);
  if (!write) {
    std::cout << canonical;
    return 0;
  }
  std::ofstream out(path, std::ios::binary);
  out << canonical;
  if (!out) throw solver::inputErrorIn(path, "cannot write");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"ails-dsl: check, run and inspect ruin heuristics written in the .rh language"};
  app.require_subcommand(1);
  app.set_version_flag("--version", app::versionText("ails-dsl"));

  std::vector<std::string> checkFiles;
  std::string format = "text";
  CLI::App* check = app.add_subcommand("check", "Check .rh files: exit 0 when all are valid, 1 with diagnostics");
  check->add_option("files", checkFiles, "Heuristic files")->required();
  check->add_option("--format", format, "Diagnostics as text (stderr) or json (stdout)")
      ->check(CLI::IsMember({"text", "json"}))
      ->capture_default_str();

  RunArgs run;
  CLI::App* runCommand = app.add_subcommand(
      "run", "Build an AILS solution (greedy + local search), run the heuristic once, print selection and status");
  runCommand->add_option("file", run.file, "Heuristic file")->required();
  runCommand->add_option("--instance", run.instance, "CVRPLIB instance")->required();
  runCommand->add_option("--omega", run.omega, "Customers to select")
      ->capture_default_str()
      ->check(CLI::Range(1, 1000000));
  runCommand->add_option("--seed", run.seed, "Random seed (solution and heuristic)")->capture_default_str();
  runCommand->add_option("--backend", run.backend, "auto (the JIT when built in), jit or interp")
      ->capture_default_str();
  runCommand->add_option("--param", run.params, "Parameter setting name=value, repeatable");
  runCommand->add_option("--fuel", run.fuel, "Loop iterations allowed")
      ->capture_default_str()
      ->check(CLI::Range(1LL, 1LL << 50));
  runCommand->add_flag("--json", run.json, "One JSON object on stdout");

  std::string irFile;
  CLI::App* ir = app.add_subcommand("ir", "Print the optimised (O2) LLVM IR the JIT compiles");
  ir->add_option("file", irFile, "Heuristic file")->required();

  std::string fmtFile;
  bool write = false;
  CLI::App* fmt = app.add_subcommand("fmt", "Print the canonical form (the identity used to detect duplicates)");
  fmt->add_option("file", fmtFile, "Heuristic file")->required();
  fmt->add_flag("--write,-w", write, "Rewrite the file in place");

  CLI::App* reference = app.add_subcommand("reference", "Print the language reference (markdown)");

  app::checkNumericOptions(app);
  app::ErrorReport errors;
  errors.jsonCommand(runCommand, kRunSchema);
  return app::runReportingErrors(errors, [&] {
    if (const auto end = app::parseCommandLine(app, argc, argv, errors)) return *end;
    if (check->parsed()) return runCheck(checkFiles, format);
    if (runCommand->parsed()) return runOnce(run);
    if (ir->parsed()) return runIr(irFile);
    if (fmt->parsed()) return runFormat(fmtFile, write);
    if (reference->parsed()) std::cout << dsl::languageReference();
    return 0;
  });
}
