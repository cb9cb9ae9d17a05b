#include "solver/Ails.h"

#include "solver/Construction.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace ails::solver {

Ails::Ails(const Instance& instance, const NeighbourLists& neighbours, const AilsParams& params,
           std::vector<RuinHeuristic*> ruins, std::uint64_t seed)
    : instance_(instance), neighbours_(neighbours), params_(params), ruins_(std::move(ruins)), random_(seed) {
  if (ruins_.empty()) throw std::invalid_argument("AILS needs at least one ruin heuristic");
}

long long scaledIterations(double perCustomer, int customers) {
  return std::max<long long>(1, std::llround(perCustomer * customers));
}

SearchResult Ails::run(const StopRule& stop, SearchObserver* observer) {
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };

  LocalSearch localSearch(instance_, neighbours_, params_);
  Recreate recreate(neighbours_, params_.varphi, params_.recreate);
  RuinHost ruinHost(neighbours_);
  // The reference solution. An iteration changes it in place under a journal
  // and is undone unless its local optimum is accepted.
  WorkingSolution solution(instance_);

  buildGreedySolution(solution, neighbours_, random_, params_.construction);
  localSearch.run(solution, random_);

  SearchResult result;
  result.secondsToFirstSolution = elapsed();
  result.initialCost = solution.cost();
  result.best = solution.toSolution();
  result.cost = solution.cost();

  const int n = instance_.numCustomers();
  std::vector<OmegaControl> omegas;
  for (std::size_t h = 0; h < ruins_.size(); ++h) {
    omegas.emplace_back(params_.dMax, params_.gamma, n);
    result.ruins.push_back({ruins_[h]->name(), 0, 0, 0, {}, {}});
  }
  GeometricDecay referenceDistance(params_.dMax, params_.dMin);
  AcceptanceCriterion acceptance(params_.etaMin, params_.etaMax, params_.gamma);

  // The decay schedules need the run's length in iterations; under a time
  // limit it is extrapolated from the pace so far, timed from the run's start
  // or from the first iteration (ScheduleClock).
  long long iteration = 0;
  double now = elapsed(), lastTick = now;
  const double scheduleStart = params_.scheduleClock == ScheduleClock::FirstIteration ? now : 0.0;
  auto expectedIterations = [&] {
    if (stop.iterations) return static_cast<double>(*stop.iterations);
    if (stop.seconds && now > scheduleStart)
      return static_cast<double>(iteration) * *stop.seconds / (now - scheduleStart);
    return 1e6;
  };
  auto progress = [&] {
    SearchProgress p;
    p.seconds = now;
    p.iteration = iteration;
    p.bestCost = result.cost;
    p.currentCost = solution.cost();
    for (const auto& o : omegas) p.omegas.push_back(o.value());
    p.eta = acceptance.eta();
    return p;
  };
  auto finished = [&] {
    if (stop.targetCost && result.cost <= *stop.targetCost + 1e-9) return true;
    if (stop.iterations && iteration >= *stop.iterations) return true;
    if (stop.seconds && now >= *stop.seconds) return true;
    return !stop.iterations && !stop.seconds && !stop.targetCost;
  };
  if (observer) observer->onImprovement(progress());

  std::vector<int> removed;
  while (!finished()) {
    ++iteration;
    const int h = random_.below(static_cast<int>(ruins_.size()));
    const auto& selection = ruinHost.select(*ruins_[h], solution, omegas[h].omega(), random_, result.ruins[h].faults);
    removed.assign(selection.begin(), selection.end());
    solution.beginJournal();
    solution.clearChangedNodes();
    for (int c : removed) solution.remove(c);
    const InsertionRule rule = random_.below(2) ? InsertionRule::Cost : InsertionRule::Distance;
    recreate.insertAll(solution, removed, rule, random_);
    localSearch.run(solution, random_);
    ++result.ruins[h].uses;

    const double distance = solution.edgeDistanceToJournalStart();
    const double cost = solution.cost();
    now = elapsed();
    if (cost < result.cost - params_.epsilon) {
      result.cost = cost;
      result.best = solution.toSolution();
      result.secondsToBest = now;
      result.iterationOfBest = iteration;
      ++result.ruins[h].improvements;
      if (observer) observer->onImprovement(progress());
    }
    referenceDistance.step(expectedIterations());
    omegas[h].record(distance, referenceDistance.value());
    if (!acceptance.accept(cost, expectedIterations())) solution.rollBack();
    if (observer && now - lastTick >= 0.5) {
      lastTick = now;
      observer->onTick(progress());
    }
  }
  result.iterations = iteration;
  result.seconds = elapsed();
  for (std::size_t h = 0; h < ruins_.size(); ++h) {
    result.ruins[h].finalOmega = omegas[h].value();
    result.ruins[h].lastFault = ruins_[h]->lastFault();
  }
  result.moves = localSearch.stats();
  return result;
}

}  // namespace ails::solver
