#include "tests/dsl/DslTestSupport.h"

#include "dsl/DslRuin.h"
#include "solver/CvrplibReader.h"

#include <stdexcept>

namespace ails::dsl::testing {

std::string instancePath(const std::string& name) { return std::string(AILS_INSTANCES_DIR) + "/" + name; }

solver::Instance readInstance(const std::string& name) { return solver::readCvrplib(instancePath(name)); }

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
  std::string s = std::string("status ") + statusCode(r.status) + " site " + std::to_string(r.site) + " fuel " +
                  std::to_string(r.fuelUsed) + " selection";
  for (int c : r.selection) s.append(" ").append(std::to_string(c));
  return s + " next-random " + std::to_string(r.randomAfter);
}

RunRecord runOn(const std::shared_ptr<const CheckedProgram>& program, loader::Backend backend, const solver::StartingState& state,
                int omega, std::uint64_t seed, std::int64_t fuel, std::vector<double> params) {
  if (params.empty()) params = loader::bindParameters(program->program, {}, "test");
  DslRuin ruin(program, loader::makeExecutable(program, backend), params, fuel, program->program.name);
  solver::Random random(seed);
  std::vector<int> selected;
  ruin.select(state.view(), omega, random, selected);
  const RunOutcome& outcome = ruin.lastOutcome();
  return {outcome.status, outcome.site, outcome.fuelUsed, selected, random.next()};
}

std::shared_ptr<const CheckedProgram> compileText(const std::string& text, std::string* errors,
                                                  const std::string& name) {
  const SourceFile file(name, text);
  Diagnostics diagnostics;
  auto program = compileFrontEnd(file, diagnostics);
  if (errors) *errors = renderBrief(file, diagnostics.list());
  return program;
}

}  // namespace ails::dsl::testing
