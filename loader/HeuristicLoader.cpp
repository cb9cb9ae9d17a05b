#include "loader/HeuristicLoader.h"

#include "dsl/Interpreter.h"
#include "loader/ParameterBinding.h"
#include "loader/ProgramLoader.h"
#include "loader/RuinSpec.h"
#ifdef AILS_HAVE_JIT
#include "jit/Jit.h"
#endif

namespace ails::loader {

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
  std::vector<dsl::ParamValue> params = bindParameters(program->program, spec.assignments, "--ruin " + value);
  std::string label = program->program.name;
  for (const auto& a : spec.assignments) label += (label.size() == program->program.name.size() ? ":" : ",") + a;
  auto code = makeExecutable(program, backend);
  return std::make_unique<dsl::DslRuin>(program, std::move(code), std::move(params), fuel, label);
}

}  // namespace ails::loader
