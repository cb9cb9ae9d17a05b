#pragma once
// Shared by the DSL tests: solution states to run heuristics against, and a
// run of a program on one back end with everything observable recorded.

#include "dsl/Frontend.h"
#include "loader/HeuristicLoader.h"
#include "loader/ParameterBinding.h"
#include "loader/ProgramLoader.h"
#include "solver/StartingState.h"
#include "tests/solver/TestData.h"

#include <memory>
#include <string>
#include <vector>

namespace ails::test {

// The same instance with distances computed from coordinates (no dense matrix).
solver::Instance withoutDenseMatrix(const solver::Instance& instance);

struct RunRecord {
  dsl::RuntimeStatus status;
  int site;
  std::int64_t fuelUsed;
  std::vector<int> selection;
  std::uint64_t randomAfter;  // the next draw of the stream after the run

  bool operator==(const RunRecord&) const = default;
};
std::string describe(const RunRecord& r);

RunRecord runOn(const std::shared_ptr<const dsl::CheckedProgram>& program, loader::Backend backend,
                const solver::StartingState& state, int omega, std::uint64_t seed, std::int64_t fuel,
                std::vector<dsl::ParamValue> params = {});

// The checked program, or null with the diagnostics in brief form in `errors`.
std::shared_ptr<const dsl::CheckedProgram> compileText(const std::string& text, std::string* errors = nullptr,
                                                       const std::string& name = "test.rh");

}  // namespace ails::test
