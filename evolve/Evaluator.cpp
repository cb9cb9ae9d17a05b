#include "evolve/Evaluator.h"

#include "loader/HeuristicLoader.h"
#include "loader/ParameterBinding.h"
#include "solver/Ails.h"
#include "solver/CvrplibReader.h"
#include "solver/SolutionChecker.h"

#include <algorithm>
#include <ctime>

namespace ails::evolve {

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

TrainingSet::TrainingSet(std::vector<TrainingInstance> instances, std::vector<std::uint64_t> seeds)
    : instances_(std::move(instances)) {
  for (const auto& t : instances_) {
    Loaded l;
    l.instance = std::make_unique<solver::Instance>(solver::readCvrplib(t.path));
    l.neighbours = std::make_unique<solver::NeighbourLists>(*l.instance, std::max(params_.knnSize, params_.varphi));
    loaded_.push_back(std::move(l));
  }
  for (int i = 0; i < static_cast<int>(instances_.size()); ++i)
    for (std::uint64_t s : seeds) jobs_.push_back({i, s});
}

JobResult TrainingSet::run(const std::shared_ptr<const dsl::CheckedProgram>& program, const Job& job,
                           const EvaluationBudget& budget, loader::Backend backend) const {
  JobResult result;
  const double cpuStart = threadCpuSeconds();
  try {
    const solver::Instance& instance = *loaded_[job.instance].instance;
    std::vector<dsl::ParamValue> params = loader::bindParameters(program->program, {}, program->file.name());
    dsl::DslRuin ruin(program, loader::makeExecutable(program, backend), std::move(params), budget.fuel,
                      program->program.name);
    solver::Ails ails(instance, *loaded_[job.instance].neighbours, params_, {&ruin}, job.seed);
    solver::StopRule stop;
    if (budget.iterationsPerCustomer > 0)
      stop.iterations = solver::scaledIterations(budget.iterationsPerCustomer, instance.numCustomers());
    else if (budget.iterations > 0)
      stop.iterations = budget.iterations;
    else
      stop.seconds = budget.seconds;
    const solver::SearchResult search = ails.run(stop);
    const solver::CheckReport check = solver::checkSolution(instance, search.best, search.cost);
    if (!check.feasible) result.error = "the checker rejected the solution: " + check.violations.front();
    result.cost = check.cost;
    result.gap = 100.0 * (check.cost - instances_[job.instance].bestKnown) / instances_[job.instance].bestKnown;
    result.iterations = search.iterations;
    result.iterationOfBest = search.iterationOfBest;
    result.seconds = search.seconds;
    if (!search.ruins.empty()) {
      result.faults = search.ruins.front().faults;
      result.lastFault = search.ruins.front().lastFault;
    }
  } catch (const std::exception& e) {
    result.error = e.what();
  }
  result.cpuSeconds = threadCpuSeconds() - cpuStart;
  return result;
}

}  // namespace ails::evolve
