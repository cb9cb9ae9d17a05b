#pragma once
// How both command lines (`ails`, `ails-dsl`) end. Exit codes:
//   0  success (also after --help)
//   1  a check failed: check-solution found the solution invalid, a bench run
//      failed, ails-dsl check found errors, ails-dsl run faulted
//   2  bad input or usage: a bad file, an unknown flag, a missing or bad
//      option value, a .rh with errors, an LLM request that failed for good;
//      "error: ..." on stderr, naming the option, file or line
//   3  internal error ("internal error: ..."), never a crash
// (and 130 after a second Ctrl-C during `ails evolve`).

#include "solver/InputError.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace ails::app {

// "ails evolve validate": the (sub)command whose options were being read.
inline std::string commandBeingParsed(const CLI::App& app) {
  std::string path = std::filesystem::path(app.get_name()).filename().string();
  for (const CLI::App* at = &app; !at->get_subcommands().empty();) {
    at = at->get_subcommands().front();
    path += " " + at->get_name();
  }
  return path;
}

// Fills the options' variables from the command line. Returns the exit code
// when the program ends here: 0 after --help (printed), 2 for a command line
// CLI11 rejects (an unknown flag, a missing file, a value out of range, ...).
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& help) {
    return app.exit(help);
  } catch (const CLI::ParseError& e) {
    std::cerr << "error: " << e.what() << "\n(`" << commandBeingParsed(app) << " --help` lists the options)\n";
    return 2;
  }
}

template <class Command>
int runReportingErrors(Command command) {
  try {
    return command();
  } catch (const solver::InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << '\n';
    return 3;
  }
}

}  // namespace ails::app
