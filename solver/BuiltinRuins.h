#pragma once
// AILS-II's two ruin heuristics (Perturbation/Concentric.java, Sequential.java).

#include "solver/RuinHeuristic.h"

#include <memory>

namespace ails::solver {

// A random customer and its nearest neighbours, omega in all.
class ConcentricRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "concentric"; }
  int select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) override;
};

// Strings of consecutive customers along routes, each starting after a random
// customer, until omega are taken.
class SequentialRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "sequential"; }
  int select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) override;

 private:
  std::vector<char> taken_;
};

// AILS-II's concentric exactly: the random customer stays (it anchors the
// rebuilt cluster) and its omega nearest go.
class CentredConcentricRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "concentric-ails2"; }
  int select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) override;
};

// AILS-II's sequential exactly: a string jumps over customers already taken
// (Sequential.java removes them as it walks), so it only ends at its start
// or when omega are taken, and one string can empty a whole route.
class JumpingSequentialRuin : public RuinHeuristic {
 public:
  std::string name() const override { return "sequential-ails2"; }
  int select(const SolutionView& view, int omega, Random& random, SelectionBuffer& selected) override;

 private:
  std::vector<char> taken_;
};

// The names makeBuiltinRuin knows, for messages.
std::string builtinRuinNames();

// nullptr when `name` is not a built-in.
std::unique_ptr<RuinHeuristic> makeBuiltinRuin(const std::string& name);

}  // namespace ails::solver
