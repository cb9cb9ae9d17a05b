#pragma once
// Shared fixtures: the bundled instances and random solutions for the tests.

#include "solver/Instance.h"
#include "solver/Random.h"
#include "solver/Solution.h"

#include <string>

namespace ails::test {

std::string instancePath(const std::string& file);
const solver::Instance& x101();
// Customers spread at random over `routes` routes, capacity ignored.
solver::Solution randomSolution(const solver::Instance& instance, int routes, solver::Random& random);
// A small random EUC_2D instance as CVRPLIB text.
std::string randomInstanceText(int customers, int capacity, std::uint64_t seed);

}  // namespace ails::test
