#pragma once
// `ails check-solution INSTANCE SOL`: the independent checker on the command line.

#include <CLI/CLI.hpp>

#include <string>

namespace ails::app {

struct CheckSolutionArgs {
  std::string instance, solution;
  bool noRound = false, json = false, verbose = false;
};

CLI::App* addCheckSolutionCommand(CLI::App& app, CheckSolutionArgs& args);
int runCheckSolution(const CheckSolutionArgs& args);

}  // namespace ails::app
