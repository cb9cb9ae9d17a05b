#include "app/HeuristicLoader.h"

#include "dsl/Interpreter.h"
#include "solver/InputError.h"
#ifdef AILS_HAVE_JIT
#include "jit/Jit.h"
#endif

#include <filesystem>
#include <fstream>
#include <sstream>

namespace ails::app {

bool jitAvailable() {
#ifdef AILS_HAVE_JIT
  return true;
#else
  return false;
#endif
}

Backend parseBackend(const std::string& name) {
  if (name == "auto") return jitAvailable() ? Backend::Jit : Backend::Interpreter;
  if (name == "interp") return Backend::Interpreter;
  if (name == "jit") {
    if (!jitAvailable()) throw solver::InputError("--backend jit: this build has no JIT (LLVM 16 was not found)");
    return Backend::Jit;
  }
  throw solver::InputError("--backend " + name + ": expected auto, jit or interp");
}

bool isDslRuin(const std::string& value) {
  const auto colon = value.find(".rh:");
  return colon != std::string::npos || (value.size() > 3 && value.compare(value.size() - 3, 3, ".rh") == 0);
}

RuinSpec parseRuinSpec(const std::string& value) {
  RuinSpec spec;
  const auto colon = value.find(".rh:");
  if (colon == std::string::npos) {
    spec.path = value;
    return spec;
  }
  spec.path = value.substr(0, colon + 3);
  std::stringstream settings(value.substr(colon + 4));
  for (std::string item; std::getline(settings, item, ',');)
    if (!item.empty()) spec.assignments.push_back(item);
  return spec;
}

std::string readHeuristicFile(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::is_regular_file(path, error))
    throw solver::InputError(path + ": " + (std::filesystem::exists(path, error) ? "not a regular file" : "no such file"));
  std::ifstream in(path, std::ios::binary);
  if (!in) throw solver::InputError(path + ": cannot open the heuristic file");
  std::string text;
  text.resize(dsl::kMaxSourceBytes + 1);
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  return text;
}

std::shared_ptr<const dsl::CheckedProgram> loadProgram(const std::string& path) {
  const dsl::SourceFile file(path, readHeuristicFile(path));
  dsl::Diagnostics diagnostics;
  auto program = dsl::compileFrontEnd(file, diagnostics);
  if (!program) {
    std::string rendered = dsl::renderText(file, diagnostics.list());
    if (!rendered.empty() && rendered.back() == '\n') rendered.pop_back();
    throw solver::InputError(std::to_string(diagnostics.size()) + " error(s) in " + path + "\n" + rendered);
  }
  return program;
}

std::unique_ptr<dsl::Executable> makeExecutable(std::shared_ptr<const dsl::CheckedProgram> program, Backend backend) {
#ifdef AILS_HAVE_JIT
  if (backend == Backend::Jit) return jit::compileWithJit(std::move(program));
#endif
  (void)backend;
  return dsl::makeInterpreter(std::move(program));
}

std::unique_ptr<dsl::DslRuin> loadDslRuin(const std::string& value, Backend backend, std::int64_t fuel) {
  const RuinSpec spec = parseRuinSpec(value);
  auto program = loadProgram(spec.path);
  std::vector<double> params = dsl::bindParameters(program->program, spec.assignments, "--ruin " + value);
  std::string label = program->program.name;
  for (const auto& a : spec.assignments) label += (label.size() == program->program.name.size() ? ":" : ",") + a;
  auto code = makeExecutable(program, backend);
  return std::make_unique<dsl::DslRuin>(program, std::move(code), std::move(params), fuel, label);
}

}  // namespace ails::app
