#pragma once
// A generator that needs no LLM: typed edits of the parents' syntax trees.
// O1 builds a program of a new form from a skeleton with sampled score
// expressions; O2 grafts a sub-expression (or statement) of one parent into
// another; O3 mutates one parent's structure (an expression re-sampled, an
// operator changed, a guard inserted, a statement dropped, a loop re-sourced);
// O4 re-samples the constants and parameter defaults of one parent. Each
// result is printed and checked again; rejected attempts are retried.

#include "evolve/Generator.h"

namespace ails::evolve {

// Version 1 had O1's first six forms; version 2 added five from the LLM's
// answers. An archive records the version it was made with, so that a replay
// of an older run draws the same candidates.
inline constexpr int kOfflineGeneratorVersion = 2;

class OfflineGenerator : public Generator {
 public:
  explicit OfflineGenerator(int version = kOfflineGeneratorVersion, int maxAttempts = 12)
      : version_(version), maxAttempts_(maxAttempts) {}
  GeneratedCandidate generate(const GenerationRequest& request) override;
  int concurrency() const override { return 8; }

 private:
  int version_;
  int maxAttempts_;
};

}  // namespace ails::evolve
