#pragma once
// The candidates a process evaluates, checked and compiled once each and
// kept by the hash of their canonical form; the most recently used stay
// compiled (each holds its JIT code), every source stays known. Thread-safe.

#include "dsl/Executable.h"
#include "dsl/Frontend.h"
#include "evolve/JobRunner.h"
#include "loader/Backend.h"

#include <cstdint>
#include <list>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace ails::evolve {

class ProgramCache {
 public:
  explicit ProgramCache(loader::Backend backend, std::size_t compiledLimit = 256);

  // The program with this hash: from `source` when given (it is then
  // remembered), else from a source given before. Throws InputError when
  // there is none, when it does not check, or when its canonical form has
  // another hash.
  std::shared_ptr<const dsl::CheckedProgram> program(std::uint64_t hash, const CandidateSource* source);

 private:
  struct Compiled {
    std::shared_ptr<const dsl::CheckedProgram> program;
    std::shared_ptr<dsl::Executable> pinned;  // keeps the JIT's code for the program's runs
    std::list<std::uint64_t>::iterator recency;
  };
  loader::Backend backend_;
  std::size_t compiledLimit_;
  mutable std::mutex mutex_;
  std::map<std::uint64_t, CandidateSource> sources_;
  std::map<std::uint64_t, Compiled> compiled_;
  std::list<std::uint64_t> recency_;  // most recent first
};

}  // namespace ails::evolve
