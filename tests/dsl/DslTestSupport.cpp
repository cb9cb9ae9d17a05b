#include "tests/dsl/DslTestSupport.h"

#include "dsl/DslRuin.h"

#include <cstdlib>
#include <stdexcept>

namespace ails::test {
namespace {
// A test binary run by hand leaves the user's persistent JIT cache alone too (tests/TestEnvironment.cmake).
[[maybe_unused]] const bool kNoHomeCache = setenv("AILS_JIT_CACHE", "off", /*overwrite=*/0) == 0;
}  // namespace

solver::Instance withoutDenseMatrix(const solver::Instance& instance) {
  Eigen::Matrix<double, Eigen::Dynamic, 2> coords(instance.numNodes(), 2);
  std::vector<int> ids;
  for (int i = 0; i < instance.numNodes(); ++i) {
    coords(i, 0) = instance.x(i);
    coords(i, 1) = instance.y(i);
    ids.push_back(instance.fileId(i));
  }
  return solver::Instance(instance.name(), instance.capacity(), instance.demands(), coords, instance.rule(), {}, ids);
}

std::string describe(const RunRecord& r) {
  std::string s = std::string("status ") + dsl::statusCode(r.status) + " site " + std::to_string(r.site) + " fuel " +
                  std::to_string(r.fuelUsed) + " selection";
  for (int c : r.selection) s.append(" ").append(std::to_string(c));
  return s + " next-random " + std::to_string(r.randomAfter);
}

RunRecord runOn(const std::shared_ptr<const dsl::CheckedProgram>& program, loader::Backend backend,
                const solver::StartingState& state, int omega, std::uint64_t seed, std::int64_t fuel,
                std::vector<dsl::ParamValue> params) {
  if (params.empty()) params = loader::bindParameters(program->program, {}, "test");
  dsl::DslRuin ruin(program, loader::makeExecutable(program, backend), params, fuel, program->program.name);
  solver::Random random(seed);
  solver::SelectionBuffer selected;
  ruin.select(state.view(), omega, random, selected);
  const dsl::RunOutcome& outcome = ruin.lastOutcome();
  return {outcome.status, outcome.site, outcome.fuelUsed, selected.toVector(), random.next()};
}

std::shared_ptr<const dsl::CheckedProgram> compileText(const std::string& text, std::string* errors,
                                                       const std::string& name) {
  const dsl::SourceFile file(name, text);
  dsl::Diagnostics diagnostics;
  auto program = dsl::compileFrontEnd(file, diagnostics);
  if (errors) *errors = dsl::renderBrief(file, diagnostics);
  return program;
}

}  // namespace ails::test
