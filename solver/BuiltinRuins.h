#pragma once
// AILS-II's two ruin heuristics (Perturbation/Concentric.java, Sequential.java).

#include "solver/RuinHeuristic.h"

#include <memory>

namespace ails::solver {

// A random customer and its nearest neighbours, omega in all.
class ConcentricRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "concentric"; }
  int select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) override;
};

// Strings of consecutive customers along routes, each starting after a random
// customer, until omega are taken.
class SequentialRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "sequential"; }
  int select(const SolutionView& view, int omega, Random& random, std::vector<int>& selected) override;

 private:
  std::vector<char> taken_;
};

// nullptr when `name` is not a built-in.
std::unique_ptr<RuinHeuristic> makeBuiltinRuin(const std::string& name);

}  // namespace ails::solver
