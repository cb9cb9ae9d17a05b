#pragma once
// CVRPLIB `.sol` files: "Route #k: c1 c2 ..." lines and a "Cost N" line.
// Customers are numbered 1..n in file order with the depot left out, as CVRPLIB does.
// Read as the vrplib package writes them too: "Cost: N", and other "key value" or
// "key: value" lines ("Time: 3.2") ignored, their keys kept.

#include "solver/Instance.h"
#include "solver/Solution.h"

#include <optional>
#include <string>
#include <vector>

namespace ails::solver {

struct SolutionFile {
  Solution solution;
  std::optional<double> cost;
  std::vector<std::string> ignoredKeys;  // in file order
};

std::string formatSolution(const Solution& solution, double cost);
void writeSolution(const std::string& path, const Solution& solution, double cost);
// Throws InputError with file and line on malformed input.
SolutionFile readSolution(const std::string& path);
SolutionFile parseSolution(const std::string& text, const std::string& fileName);
std::string formatCost(double cost);

}  // namespace ails::solver
