#pragma once
// `ails evolve`: the paper's automatic heuristic design (run, resume,
// replay), and `ails evolve report` / `export` / `validate` on its archive.

#include "app/EvolveValidation.h"
#include "evolve/EvolveConfig.h"

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace ails::app {

struct EvolveArgs {
  evolve::EvolveConfig config;
  std::string archive = "evolve.sqlite";
  bool resume = false;
  bool generationsGiven = false;
  std::vector<std::string> instanceNames;
  std::string instancesDir;
  std::vector<std::string> seedHeuristics;
  std::string protocol = "TRAIN10";
  long long iterations = 1000;
  double iterationsPerCustomer = 0;
  double seconds = 0;
  int jobs = 0;
  double mpiTimeout = 60;
  double llmOutageLimit = 30 * 60;  // seconds; not recorded in the archive, like --jobs
  std::string llmServer = "auto";   // resolved into config.llm.server
  std::string llmMaxTokensField;    // empty: the server's default
  bool noEarlyStop = false;
  std::string earlyStopRule = "paired-test";
  std::string backend = "jit";
  bool quiet = false;
  bool noValidate = false;
  ValidateArgs validate;
  // report / export / validate
  std::string target;
  std::string svg;
  std::string html;
  bool earlyStopSweep = false;
  int top = 3;
  std::string outDir = ".";
  std::vector<std::string> others;  // fidelity
};

struct EvolveCommands {
  CLI::App* run;
  CLI::App* report;
  CLI::App* exportBest;
  CLI::App* validate;
  CLI::App* fidelity;
};

EvolveCommands addEvolveCommands(CLI::App& app, EvolveArgs& args);
// `cmd` is the parsed `evolve` command: which options were given.
int runEvolve(EvolveArgs& args, const CLI::App& cmd);
int runEvolveReport(const EvolveArgs& args);
int runEvolveExport(const EvolveArgs& args);
int runEvolveValidate(const EvolveArgs& args);
int runEvolveFidelity(const EvolveArgs& args);

}  // namespace ails::app
