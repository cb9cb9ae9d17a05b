#pragma once
// How every command line (`ails`, `ails-dsl`, the test and benchmark tools) ends. Exit codes:
//   0  success (also after --help and --version)
//   1  a check failed: check-solution found the solution invalid, a bench run
//      failed, ails-dsl check found errors, ails-dsl run faulted
//   2  bad input or usage: a bad file, an unknown flag, a missing or bad
//      option value, a .rh with errors, an LLM request that failed for good;
//      "error: ..." on stderr, naming the option, file or line
//   3  internal error ("internal error: ..."), never a crash
// (and 130 after a second Ctrl-C during `ails evolve`).
// A command run with --json also prints its failure on stdout as
// {"schema": ..., "error": {"code", "message", "file", "line"}} (docs/json-schema.md).

#include "solver/InputError.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <exception>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>

namespace ails::app {

inline constexpr int kExitCheckFailed = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitInternalError = 3;

// The subcommands being parsed, deepest last: {ails, evolve, validate}.
inline std::vector<const CLI::App*> commandsBeingParsed(const CLI::App& app) {
  std::vector<const CLI::App*> path{&app};
  while (!path.back()->get_subcommands().empty()) path.push_back(path.back()->get_subcommands().front());
  return path;
}

// "ails evolve validate": the (sub)command whose options were being read.
inline std::string commandBeingParsed(const CLI::App& app) {
  std::string path;
  for (const CLI::App* at : commandsBeingParsed(app))
    path += (path.empty() ? std::filesystem::path(at->get_name()).filename().string() : " " + at->get_name());
  return path;
}

// One line of JSON; bytes that are not UTF-8 (a Latin-1 file name) become U+FFFD rather than an exception.
inline std::string jsonLine(const nlohmann::json& document) {
  return document.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

// {"code", "message", "file", "line"}: file and line null when unknown.
inline nlohmann::json errorJson(int code, const std::string& message, const std::string& file = "", int line = 0) {
  return {{"code", code},
          {"message", message},
          {"file", file.empty() ? nlohmann::json(nullptr) : nlohmann::json(file)},
          {"line", line > 0 ? nlohmann::json(line) : nlohmann::json(nullptr)}};
}

// Where a failure is reported: "error: ..." on stderr always, and, once the
// command line asked a command that has --json for it, a JSON error object on stdout.
class ErrorReport {
 public:
  // `command --json` prints documents of `schema`.
  void jsonCommand(const CLI::App* command, std::string schema) { schemas_[command] = std::move(schema); }

  // After parsing (or failing to): JSON errors from here on if the command being parsed has
  // --json and the command line has it (read from argv, as a failed parse may not have set the flag).
  void noteCommandLine(const CLI::App& app, int argc, char** argv) {
    const auto path = commandsBeingParsed(app);
    const auto schema = schemas_.find(path.back());
    const bool asked =
        std::any_of(argv + 1, argv + argc, [](const char* word) { return std::string(word) == "--json"; });
    if (schema != schemas_.end() && asked) jsonSchema_ = schema->second;
  }

  int fail(int code, const std::string& message, const std::string& file = "", int line = 0) const {
    std::cerr << (code == kExitInternalError ? "internal error: " : "error: ") << message << '\n';
    if (!jsonSchema_.empty())
      std::cout << jsonLine({{"schema", jsonSchema_}, {"error", errorJson(code, message, file, line)}}) << std::endl;
    return code;
  }

 private:
  std::map<const CLI::App*, std::string> schemas_;
  std::string jsonSchema_;
};

// Fills the options' variables from the command line. Returns the exit code
// when the program ends here: 0 after --help or --version (printed), 2 for a
// command line CLI11 rejects (an unknown flag, a missing file, a value out of range, ...).
inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv, ErrorReport& errors) {
  try {
    app.parse(argc, argv);
    errors.noteCommandLine(app, argc, argv);
    return std::nullopt;
  } catch (const CLI::Success& helpOrVersion) {
    return app.exit(helpOrVersion);
  } catch (const CLI::ParseError& e) {
    errors.noteCommandLine(app, argc, argv);
    const int code = errors.fail(kExitBadInput, e.what());
    std::cerr << "(`" << commandBeingParsed(app) << " --help` lists the options)\n";
    return code;
  }
}

inline std::optional<int> parseCommandLine(CLI::App& app, int argc, char** argv) {
  ErrorReport plain;
  return parseCommandLine(app, argc, argv, plain);
}

template <class Command>
int runReportingErrors(const ErrorReport& errors, Command command) {
  try {
    return command();
  } catch (const solver::InputError& e) {
    return errors.fail(kExitBadInput, e.what(), e.file(), e.line());
  } catch (const std::exception& e) {
    return errors.fail(kExitInternalError, e.what());
  }
}

template <class Command>
int runReportingErrors(Command command) {
  return runReportingErrors(ErrorReport{}, command);
}

}  // namespace ails::app
