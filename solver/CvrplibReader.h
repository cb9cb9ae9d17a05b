#pragma once
// Reader for CVRPLIB / TSPLIB `.vrp` files (see DESIGN.md "Solver").

#include "solver/Instance.h"

#include <string>

namespace ails::solver {

struct ReadOptions {
  bool roundDistances = true;  // EUC_2D rounded to the nearest integer, as CVRPLIB does
};

// Throws InputError naming the file and line on malformed, truncated or
// unsupported input (a constraint the solver does not model is an error).
Instance readCvrplib(const std::string& path, const ReadOptions& options = {});
Instance parseCvrplib(const std::string& text, const std::string& fileName, const ReadOptions& options = {});

}  // namespace ails::solver
